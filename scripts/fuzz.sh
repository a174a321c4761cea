#!/usr/bin/env bash
# The libFuzzer targets of tests/fuzz: builds them with clang under ASan+UBSan in their own build
# folder, makes their seed corpora (tests/fuzz/seeds, the presets, and a checkpoint, AOV EXR and
# VDB from the Release `rivulet`) and runs each for a fixed time. Any finding fails the script,
# with the input that found it saved in the corpus folder as crash-*/leak-*/timeout-*.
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

failed=()
for t in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$t"
  mkdir -p "$corpus"
  echo "fuzz: $t for ${seconds}s"
  log="$build/fuzz-corpus/$t.log"
  (cd "$corpus" && ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
    LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "../../tests/fuzz/rivulet_${t}_fuzz" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2560 -print_final_stats=1 . "../../fuzz-seeds/$t") > "$log" 2>&1 || true
  grep -E "^stat::(number_of_executed_units|peak_rss_mb)|ERROR|SUMMARY|^Done" "$log" || true
  echo "fuzz: $t corpus: $(find "$corpus" -maxdepth 1 -type f | wc -l) files"
  if ls "$corpus"/crash-* "$corpus"/leak-* "$corpus"/timeout-* "$corpus"/oom-* > /dev/null 2>&1; then
    failed+=("$t")
  fi
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: findings in: ${failed[*]} (inputs in $build/fuzz-corpus/<target>/)"
  exit 1
fi
echo "fuzz: ${#targets[@]} targets ran ${seconds}s each with no finding"
