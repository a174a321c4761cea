#!/usr/bin/env bash
# README command 2: install what is missing, build, and run the whole test suite.
#   RIVULET_BUILD_DIR   build folder (default build)
#   RIVULET_SANITIZE=ON address+undefined sanitizer build (long demo-style tests left out)
#   RIVULET_WERROR=ON   warnings are errors (CI)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build=${RIVULET_BUILD_DIR:-build}
sanitize=${RIVULET_SANITIZE:-OFF}
type=Release
[[ "$sanitize" == ON ]] && type=RelWithDebInfo
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE="$type" -DRIVULET_SANITIZE="$sanitize" \
  -DRIVULET_WERROR="${RIVULET_WERROR:-OFF}"
cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=1}
exclude=()
[[ "$sanitize" == ON ]] && exclude=(-LE long)
ctest --test-dir "$build" -j"$(nproc)" --output-on-failure --timeout 900 "${exclude[@]}"
