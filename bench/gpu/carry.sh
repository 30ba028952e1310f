#!/usr/bin/env bash
# Gathers what bench/gpu/suite.sh needs on the GPU machine into one folder under the device
# tool's 64 MiB carry limit: from the folder of bench/gpu/prepare.sh (binaries stripped), the case
# with rocks packed by bench/gpu/pack_case.sh into <build>/bodies/dambreak3d_debris, and
# optionally baseline scree-solver binaries (e.g. built at earlier commits), xz-compressed under
# their file names, which suite.sh unpacks and passes to the benchmarks as SCREE_BENCH_BASELINE
# (one: to bench/gpu/run.sh and bench/gpu/bodies.sh; several: to run.sh, labelled by file name).
# Usage: bench/gpu/carry.sh [build folder (build-gpu)] [carry folder (build-gpu-carry)]
#        [baseline solver ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-gpu}
carry=${2:-build-gpu-carry}
baselines=("${@:3}")
rm -rf "$carry"
mkdir -p "$carry/solver" "$carry/tests/gpu" "$carry/validation/dem"
binaries=(solver/scree-solver tests/gpu/gpu_parity_tests tests/gpu/gpu_body_parity_tests
  tests/gpu/gpu_memory_tests tests/gpu/gpu_validation_tests validation/scree-measure
  validation/dem/scree-validate-dem)
for binary in "${binaries[@]}"; do
  cp "$build/$binary" "$carry/$binary"
  strip "$carry/$binary"
done
cp -r "$build/tools" "$carry/"
strip "$carry/tools/scree-gencase"
for optional in shared prebuilt.tar.xz bodies cases; do
  [ -e "$build/$optional" ] && cp -r "$build/$optional" "$carry/"
done
# GPU ranks (gpu_rank_tests): the test, the solver built with MPI and Open MPI itself, compressed
# (run.sh unpacks them).
if [ -e "$build/mpi/mpi.tar.xz" ] && [ -e "$build/tests/gpu/gpu_rank_tests" ]; then
  mkdir -p "$carry/mpi"
  cp "$build/mpi/mpi.tar.xz" "$carry/mpi/"
  strip -o "$carry/mpi/scree-solver" "$build/mpi/scree-solver"
  strip -o "$carry/mpi/gpu_rank_tests" "$build/tests/gpu/gpu_rank_tests"
  xz -T"$(nproc)" -9 "$carry/mpi/scree-solver" "$carry/mpi/gpu_rank_tests"
fi
for baseline in "${baselines[@]}"; do
  mkdir -p "$carry/baseline"
  strip -o "$carry/baseline/$(basename "$baseline")" "$baseline"
  xz -T"$(nproc)" -9 "$carry/baseline/$(basename "$baseline")"
done
# The CUDA binaries shrink about 5x: packed here, unpacked by unpack_carry.sh (run.sh, suite.sh).
for binary in "${binaries[@]}"; do
  [ "$(stat -c %s "$carry/$binary")" -gt 4000000 ] && xz -T"$(nproc)" -6 "$carry/$binary"
done
bytes=$(du -sb "$carry" | cut -f1)
echo "$carry: $bytes bytes ($(( bytes * 100 / (64 * 1024 * 1024) )) % of the 64 MiB carry limit)"
[ "$bytes" -lt $((64 * 1024 * 1024)) ] || { echo "too large to carry: leave something out"; exit 1; }
