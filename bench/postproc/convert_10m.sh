#!/usr/bin/env bash
# Postproc benchmark: one ~10 M-particle frame (the SPHERIC test 2 dam break at dp = 0.0044 m:
# 9.87 M particles; dp = 0.005 gives 6.9 M; from scree-gencase) converted to .vtp (uncompressed and
# LZ4), and one PIV plane (the x-z mid-plane y = 0.5 of the tank) extracted from it. Prints the
# wall seconds of each step; record them in docs/benchmarks.md with the machine and date.
#   bench/postproc/convert_10m.sh [BUILD_DIR (build)] [WORK_DIR (/tmp/scree-bench-postproc)] [DP]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
work="${2:-/tmp/scree-bench-postproc}"
dp="${3:-0.0044}"
gencase="$build/gencase/scree-gencase"
postproc="$build/postproc/scree-postproc"
for tool in "$gencase" "$postproc"; do
  [ -x "$tool" ] || { echo "convert_10m: $tool not built (cmake --build $build)" >&2; exit 1; }
done

seconds() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

rm -rf "$work"
mkdir -p "$work/out/frames"
start=$(seconds)
"$gencase" "$root/cases/dambreak3d/case.xml" "$work/case" --dp "$dp" --quiet
end=$(seconds)
echo "gencase (dp = $dp): $(elapsed "$start" "$end") s"
# The initial particles are a frame file: use them as frame 0 of a run (time 0).
ln -f "$work/case/particles.bin" "$work/out/frames/frame_000000.bin" 2>/dev/null ||
  cp "$work/case/particles.bin" "$work/out/frames/frame_000000.bin"
particles=$(awk -F' = ' '$1 == "fluid_count" || $1 == "boundary_count" { n += $2 } END { print n }' \
  "$work/case/parameters.txt")
echo "particles: $particles  frame: $(du -h "$work/out/frames/frame_000000.bin" | cut -f1)"

for compression in none lz4; do
  start=$(seconds)
  "$postproc" vtk "$work/out" --out "$work/vtk_$compression" --compression "$compression" \
    --force --quiet > /dev/null
  end=$(seconds)
  echo "vtk ($compression): $(elapsed "$start" "$end") s, \
$(du -h "$work/vtk_$compression/particles_000000.vtp" | cut -f1)"
done

start=$(seconds)
"$postproc" piv "$work/out" --case "$work/case" --origin 0 0.5 0 --axis1 3.22 0 0 \
  --axis2 0 0 0.6 --window 0.02 --spacing 0.01 --thickness 0.01 --out "$work/piv" > "$work/piv.log"
end=$(seconds)
echo "piv (x-z plane y = 0.5, W 0.02, S 0.01, T 0.01): $(elapsed "$start" "$end") s; $(head -1 "$work/piv.log")"
echo "bench files in $work (delete when done)"
