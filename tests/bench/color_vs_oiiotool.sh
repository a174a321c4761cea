#!/bin/bash
# 2K plate from ARRI LogC3 (EI800) to ACEScg: rivulet's ColorSystem::convert (color_bench)
# against `oiiotool --colorconvert` on the same frame and the same config (target
# <= 1.2x, docs/benchmarks.md). The frame is the Beachball plate resized to 2048x1556 and encoded to LogC3 by
# oiiotool. oiiotool reads first (-i:now=1), so its --runstats "colorconvert" line is the
# conversion alone; OIIO's Python ImageBufAlgo.colorconvert is timed too, in-process, for a
# figure with more digits. Runs alternate so they share the machine's load; medians of RUNS.
# Usage: tests/bench/color_vs_oiiotool.sh BUILD_DIR [RUNS]  (BUILD_DIR configured with
#        -DRIVULET_BUILD_BENCHMARKS=ON and the color_bench target built)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:?usage: $0 BUILD_DIR [RUNS]}
runs=${2:-7}
bench="$build/tests/bench/color_bench"
config="$root/config/ocio/config.ocio"
plates="$root/../shared/plates/openexr-images"
[ -x "$bench" ] || { echo "no $bench: build the color_bench target" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "oiiotool not found" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
plate="$tmp/plate_logc3_2k.exr"
if [ -f "$plates/Beachball/singlepart.0001.exr" ]; then
  oiiotool --colorconfig "$config" "$plates/Beachball/singlepart.0001.exr" --ch R,G,B,A --fullpixels \
    --resize 2048x1556 --colorconvert ACEScg "ARRI LogC3 (EI800)" -d float -o "$plate"
else
  oiiotool --pattern fill:topleft=0.2,0.3,0.4:topright=0.6,0.5,0.4:bottomleft=0.3,0.6,0.2:bottomright=0.7,0.7,0.7 \
    2048x1556 4 -d float -o "$plate"
fi
export RIVULET_BENCH_PLATE="$plate"

rgba=() rgb=() oiio=() py=()
for ((k = 0; k < runs; ++k)); do
  "$bench" --benchmark_format=json --benchmark_min_time=1 >"$tmp/b.json" 2>/dev/null
  read -r a b < <(/usr/bin/python3 -c '
import json, sys
b = {x["name"]: x["real_time"] for x in json.load(open(sys.argv[1]))["benchmarks"]}
print(b["BM_LogC3ToAcesCgRgba/real_time"], b["BM_LogC3ToAcesCgRgb/real_time"])
' "$tmp/b.json")
  rgba+=("$a") rgb+=("$b")
  o=$(oiiotool -i:now=1 "$plate" --ch R,G,B --colorconfig "$config" \
        --colorconvert "ARRI LogC3 (EI800)" ACEScg --runstats 2>&1 |
      awk '$1 == "colorconvert" {print $3 * 1000}')
  oiio+=("$o")
  p=$(/usr/bin/python3 - "$plate" "$config" <<'PY'
import sys, time
import OpenImageIO as oiio
src = oiio.ImageBuf(sys.argv[1])
src = oiio.ImageBufAlgo.channels(src, (0, 1, 2))
times = []
for _ in range(5):
    t0 = time.perf_counter()
    out = oiio.ImageBufAlgo.colorconvert(src, "ARRI LogC3 (EI800)", "ACEScg", colorconfig=sys.argv[2])
    times.append(time.perf_counter() - t0)
times.sort()
print(times[len(times) // 2] * 1000)
PY
)
  py+=("$p")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
ma=$(median "${rgba[@]}") mb=$(median "${rgb[@]}") mo=$(median "${oiio[@]}") mp=$(median "${py[@]}")
printf 'frame: %s (2048x1556)   runs: %d   (ms, medians)\n' "$(oiiotool --info "$plate" | sed 's/.*: *//')" "$runs"
printf 'rivulet convert, RGBA:                  %8.1f\n' "$ma"
printf 'rivulet convert, RGB:                   %8.1f\n' "$mb"
printf 'oiiotool --colorconvert (runstats):     %8.1f\n' "$mo"
printf 'OIIO ImageBufAlgo.colorconvert (py):    %8.1f\n' "$mp"
/usr/bin/python3 -c "import sys; a, b, o, p = map(float, sys.argv[1:]); print(f'ratio RGBA / oiiotool:                  {a / o:8.2f}'); print(f'ratio RGB / oiiotool:                   {b / o:8.2f}'); print(f'ratio RGB / ImageBufAlgo:               {b / p:8.2f}')" "$ma" "$mb" "$mo" "$mp"
