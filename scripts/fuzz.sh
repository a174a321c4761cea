#!/usr/bin/env bash
# The libFuzzer targets of tests/fuzz: builds them with clang under ASan+UBSan in their own build
# folder, makes their seed corpora (tests/fuzz/seeds, the presets, and a checkpoint, AOV EXR and
# VDB from the Release `rivulet`) and runs each for a fixed time (libFuzzer's fork mode, so a run
# goes on past a finding). Any finding fails the script, with the input that found it saved in the
# corpus folder as crash-*/leak-*/timeout-*/oom-*.
#   RIVULET_FUZZ_SECONDS    run time per target (default 20)
#   RIVULET_FUZZ_BUILD_DIR  build folder (default build-fuzz)
#   RIVULET_FUZZ_TARGETS    targets to run (default all six)
#   RIVULET_BINARY          the `rivulet` that makes the binary seeds (default build/bin/rivulet)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${RIVULET_FUZZ_SECONDS:-20}
build=${RIVULET_FUZZ_BUILD_DIR:-build-fuzz}
rivulet=${RIVULET_BINARY:-build/bin/rivulet}
read -r -a targets <<< "${RIVULET_FUZZ_TARGETS:-config frames corner_pin checkpoint aov_header vdb_header}"

CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRIVULET_BUILD_FUZZERS=ON -DRIVULET_BUILD_TESTS=OFF -DRIVULET_BUILD_PLUGINS=OFF \
  -DRIVULET_BUILD_PYTHON=OFF > /dev/null
fuzzers=()
for t in "${targets[@]}"; do fuzzers+=("rivulet_${t}_fuzz"); done
cmake --build "$build" -j"$(nproc)" --target "${fuzzers[@]}"

seeds="$build/fuzz-seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{config,frames,corner_pin,checkpoint,aov_header,vdb_header}
cp tests/fuzz/seeds/config/* config/presets/*.yaml "$seeds/config/"
cp tests/fuzz/seeds/frames/* "$seeds/frames/"
cp tests/fuzz/seeds/corner_pin/* "$seeds/corner_pin/"
cp tests/fuzz/seeds/vdb_header/* "$seeds/vdb_header/"  # what earlier runs found, fixed
if [[ -x "$rivulet" ]]; then
  work=$(mktemp -d)
  printf 'seed: 1\npane: { width_m: 0.04, height_m: 0.03 }\ndrops:\n  - { volume_ul: 8, x_m: 0.02, y_m: 0.02 }\n' \
    > "$work/s.yaml"
  "$rivulet" -q sim --config "$work/s.yaml" --frames 1-2 --resolution 16x12 \
    --aov "$work/a.####.exr" --vdb "$work/v.####.vdb" --vdb-points \
    --checkpoint "$work/c.####.ckpt" > /dev/null 2>&1 || true
  cp "$work"/a.*.exr "$seeds/aov_header/" 2> /dev/null || true
  cp "$work"/v.*.vdb "$seeds/vdb_header/" 2> /dev/null || true
  for c in "$work"/c.*.ckpt; do  # the target appends the checksum itself
    [[ -f "$c" ]] && head -c -8 "$c" > "$seeds/checkpoint/$(basename "$c")"
  done
  rm -rf "$work"
else
  echo "fuzz: no $rivulet: the checkpoint, AOV and VDB targets start from an empty corpus"
fi

# Under ASan a throwing operator new that cannot allocate reports out-of-memory and ends the
# process, where a normal build throws std::bad_alloc, which rivulet's readers turn into a message
# ("asks for too much memory"). An artifact whose only fault is such an allocation made inside
# OpenVDB or OpenEXR (sizes a damaged file asks for) is moved to fuzz-known/TARGET/; any other
# is a finding.
known_library_oom() {
  local report
  report=$(ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 "$1" "$2" 2>&1 || true)
  grep -q "SUMMARY: AddressSanitizer: out-of-memory" <<< "$report" &&
    grep -A2 "allocator is out of memory" <<< "$report" | grep -qE "#1 .*(libopenvdb|libOpenEXR)"
}

failed=()
for t in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$t"
  fuzzer="$PWD/$build/tests/fuzz/rivulet_${t}_fuzz"
  mkdir -p "$corpus"
  echo "fuzz: $t for ${seconds}s"
  log="$build/fuzz-corpus/$t.log"
  (cd "$corpus" && ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
    LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$fuzzer" -fork=1 -ignore_ooms=1 -ignore_crashes=1 -ignore_timeouts=1 \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -print_final_stats=1 \
    . "../../fuzz-seeds/$t") > "$log" 2>&1 || true
  grep -E "^#[0-9]+: cov|^stat::(number_of_executed_units|peak_rss_mb)|^INFO: fuzzed for" "$log" |
    tail -2 || true
  for artifact in "$corpus"/crash-* "$corpus"/oom-*; do
    [[ -f "$artifact" ]] || continue
    if known_library_oom "$fuzzer" "$artifact"; then
      mkdir -p "$build/fuzz-known/$t"
      mv "$artifact" "$build/fuzz-known/$t/"
    fi
  done
  echo "fuzz: $t corpus: $(find "$corpus" -maxdepth 1 -type f | wc -l) files"
  if [[ -n $(find "$corpus" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' \
    -o -name 'timeout-*' -o -name 'oom-*' \) -print -quit) ]]; then
    failed+=("$t")
  fi
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: findings in: ${failed[*]} (inputs in $build/fuzz-corpus/<target>/)"
  exit 1
fi
echo "fuzz: ${#targets[@]} targets ran ${seconds}s each with no finding"
