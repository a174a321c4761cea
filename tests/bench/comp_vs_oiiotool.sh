#!/bin/bash
# `rivulet comp --mode refract` on one 2K Beachball frame with ~10k drops (the acceptance
# check's layout: a 100 x 100 grid of 2-10 uL drops on a 0.4 m pane, trails on, RGBA out, LogC3
# in, ACEScg out) against oiiotool doing the nearest equivalent work on the same frame:
# colorconvert in, --st_warp:flip_t=1 with the comp's own STMap, colorconvert out (target
# <= 1.0x, docs/benchmarks.md), and the plain read-and-write floor (`oiiotool plate -o out.exr`). Also the
# cost of defocus (--fstop 2.8) and `--mode raytrace` (target <= 3x). Runs alternate so they
# share the machine's load; medians.
# Usage: tests/bench/comp_vs_oiiotool.sh BUILD_DIR [RUNS]   (the `rivulet` target built)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:?usage: $0 BUILD_DIR [RUNS]}
runs=${2:-5}
exe="$build/bin/rivulet"
config="$root/config/ocio/config.ocio"
plate="$root/../shared/plates/openexr-images/Beachball/singlepart.0001.exr"
[ -x "$exe" ] || { echo "no $exe: build the rivulet target" >&2; exit 1; }
[ -f "$plate" ] || { echo "no $plate" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 - "$tmp/c.yaml" <<'PY'
import sys
drops = "".join(f"  - {{ x_m: {0.01 + 0.38 * (i % 100) / 99:.4f}, y_m: {0.01 + 0.28 * (i // 100) / 99:.4f}, "
                f"volume_ul: {2 + i % 9} }}\n" for i in range(10000))
open(sys.argv[1], "w").write(
    "seed: 4\ntime: { fps: 24, substeps: 8 }\npane: { width_m: 0.4, height_m: 0.30390625, tilt_deg: 90 }\n"
    "surface: { advancing_deg: 100, receding_deg: 70, aff: 5.0, roughness: 0.0, grid: [10, 10] }\n"
    "rain: { rate_mm_h: 0 }\nwind: { vector_m_s: [0, 0] }\nenvironment: { humidity: 0.7 }\ndrops:\n" + drops)
PY
mkdir -p "$tmp/aov" "$tmp/o"
"$exe" sim --config "$tmp/c.yaml" --frames 1-1 --aov "$tmp/aov/a.####.exr" --resolution 2048x1556 \
  --vdb "$tmp/aov/d.####.vdb" -q
comp=("$exe" comp --plate "$plate" --plate-colorspace "ARRI LogC3 (EI800)" --aov "$tmp/aov/a.####.exr"
      --mode refract --out "$tmp/o/o.####.exr" --out-colorspace ACEScg --frames 1 --trails 12 -q)
"${comp[@]}" --layers stmap
oiiotool "$tmp/o/o.0001.exr" --ch stmap.R,stmap.G -d float -o "$tmp/st.exr"
now() { date +%s.%N; }
secs() { local t0; t0=$(now); "$@" >/dev/null 2>&1; echo "$(now) - $t0" | bc; }
ours=() defocus=() warp=() floor=() ray=()
for ((k = 0; k < runs; ++k)); do
  warp+=("$(secs oiiotool --colorconfig "$config" "$plate" --ch R,G,B --colorconvert "ARRI LogC3 (EI800)" ACEScg \
    "$tmp/st.exr" --st_warp:flip_t=1 --colorconvert ACEScg ACEScg -o "$tmp/base.exr")")
  ours+=("$(secs "${comp[@]}")")
  floor+=("$(secs oiiotool "$plate" -o "$tmp/floor.exr")")
  defocus+=("$(secs "${comp[@]}" --fstop 2.8)")
  ray+=("$(secs "${comp[@]/refract/raytrace}" --vdb "$tmp/aov/d.####.vdb")")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
m_ours=$(median "${ours[@]}") m_warp=$(median "${warp[@]}") m_floor=$(median "${floor[@]}")
m_defocus=$(median "${defocus[@]}") m_ray=$(median "${ray[@]}")
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf 'median of %d runs, seconds\n' "$runs"
printf '  oiiotool colorconvert + st_warp + colorconvert  %.2f\n' "$m_warp"
printf '  oiiotool read + write (floor)                  %.2f\n' "$m_floor"
printf '  rivulet comp --mode refract                    %.2f  (%.2fx the warp)\n' "$m_ours" \
  "$(echo "$m_ours / $m_warp" | bc -l)"
printf '  rivulet comp --mode refract --fstop 2.8        %.2f  (%.2fx the warp)\n' "$m_defocus" \
  "$(echo "$m_defocus / $m_warp" | bc -l)"
printf '  rivulet comp --mode raytrace                   %.2f  (%.2fx the warp)\n' "$m_ray" \
  "$(echo "$m_ray / $m_warp" | bc -l)"
