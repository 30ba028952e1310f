#!/usr/bin/env bash
# Sets everything up and runs the default case end to end: install dependencies, build, generate
# the 2D dam break (Martin & Moyce), run it on the CPU (or the GPU when one is present), and print
# the run summary. Output: out/dambreak2d (frames, run.json).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
export CCACHE_DIR="${CCACHE_DIR:-$root/.cache/ccache}"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j "$(nproc)" --target scree-gencase scree-solver scree-postproc
backend=auto
output="$root/out/dambreak2d"
rm -rf "$output"
"$root/scripts/scree" run "$root/cases/dambreak2d/case.xml" "$output" --backend "$backend"
echo "run summary: $output/run.json"
cat "$output/run.json"
"$root/scripts/scree" postproc vtk "$output" --out "$output/vtk"
echo "open in ParaView: $output/vtk/particles.pvd"
