#!/bin/bash
# Rasterise + write of one 2048x1152 AOV frame with 10k drops (aov_bench) against the I/O floor:
# oiiotool writing the same pixels with the same channels, types (half, thickness/mass float) and
# compression (zip). The two are run alternately so they share the machine's load; medians of
# RUNS runs and their ratio are printed (target <= 1.3x, docs/benchmarks.md).
# Usage: tests/bench/aov_vs_oiiotool.sh BUILD_DIR [RUNS]   (BUILD_DIR configured with
#        -DRIVULET_BUILD_BENCHMARKS=ON and the aov_bench target built)
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [RUNS]}
runs=${2:-7}
bench="$build/tests/bench/aov_bench"
[ -x "$bench" ] || { echo "no $bench: build the aov_bench target" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "oiiotool not found" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export RIVULET_BENCH_AOV="$tmp/ours.exr"

ours=() write=() raster=() floor=()
for ((k = 0; k < runs; ++k)); do
  "$bench" --benchmark_filter='BM_Rasterise/10000/|BM_Write|BM_RasteriseAndWrite' \
    --benchmark_format=json --benchmark_min_time=1 >"$tmp/b.json" 2>/dev/null
  read -r r w rw < <(/usr/bin/python3 -c '
import json, sys
b = {x["name"]: x["real_time"] for x in json.load(open(sys.argv[1]))["benchmarks"]}
print(b["BM_Rasterise/10000/real_time"], b["BM_Write/real_time"], b["BM_RasteriseAndWrite/10000/real_time"])
' "$tmp/b.json")
  raster+=("$r") write+=("$w") ours+=("$rw")
  # The floor: -i:now=1 reads first, so runstats' "-o" is the write alone (convert, compress, write).
  o=$(oiiotool -i:now=1 "$tmp/ours.exr" -d half -d thickness.Y=float -d mass.Y=float \
        --compression zip -o "$tmp/floor.exr" --runstats 2>&1 | awk '$1 == "-o" {print $3 * 1000}')
  floor+=("$o")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
mr=$(median "${raster[@]}") mw=$(median "${write[@]}") mo=$(median "${ours[@]}") mf=$(median "${floor[@]}")
oiiotool --info -v "$tmp/floor.exr" | grep -E "^ *(channel list|compression):" | sed 's/^ */floor file: /'
printf 'runs: %d   (ms, medians)\n' "$runs"
printf 'rivulet rasterise (10k drops):        %8.1f\n' "$mr"
printf 'rivulet write (AtomicFile, fsync):    %8.1f\n' "$mw"
printf 'rivulet rasterise + write:            %8.1f\n' "$mo"
printf 'oiiotool write, same pixels (floor):  %8.1f\n' "$mf"
/usr/bin/python3 -c "import sys; print(f'ratio rasterise+write / floor:        {float(sys.argv[1]) / float(sys.argv[2]):8.2f}')" "$mo" "$mf"
