#!/usr/bin/env bash
# README command 1: install what is missing (Debian 12), build rivulet, run the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build=${RIVULET_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
if "$build/bin/rivulet" --help | grep -q '^  demo'; then
  "$build/bin/rivulet" demo --out demo-out
else
  "$build/bin/rivulet" --version
  "$build/bin/rivulet" --help
fi
