#!/usr/bin/env bash
# Sets everything up and runs the default case end to end: install dependencies, build, generate
# the debris demo (cases/debris_demo: a small dam break carrying 16 procedural granite rocks drawn
# from a Fuller grading), run it on the GPU when one is present (else the CPU), then write the
# ParaView files (particles and rock surfaces) and the rocks' trajectory plots.
# Output: out/debris_demo (case/, frames/, run.json, body_poses.csv, vtk/, bodies/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
export CCACHE_DIR="${CCACHE_DIR:-$root/.cache/ccache}"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j "$(nproc)" --target scree-gencase scree-solver scree-postproc
backend=auto
output="$root/out/debris_demo"
rm -rf "$output"
"$root/scripts/scree" run "$root/cases/debris_demo/case.xml" "$output" --backend "$backend"
echo "run summary: $output/run.json"
cat "$output/run.json"
"$root/scripts/scree" postproc vtk "$output" --case "$output/case" --out "$output/vtk"
"$root/scripts/scree" postproc bodies "$output" --case "$output/case" --output "$output/bodies"
echo "open in ParaView: $output/vtk/particles.pvd and $output/vtk/bodies.pvd"
echo "rock trajectories: $output/bodies/trajectories.png"
