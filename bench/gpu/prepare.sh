#!/usr/bin/env bash
# Builds, on this (CPU-only) machine, everything bench/gpu/run.sh needs on the GPU machine, into
# one folder to carry (default build-gpu, < 64 MiB):
#   build-gpu/               solver, GPU tests, scree-measure and scree-validate-dem for sm_90
#                            (-DSCREE_SOLVER_ONLY=ON, no MPI; the CUDA runtime is static, ldd lists only
#                            libc/libstdc++/libgomp/libz)
#   build-gpu/tools/         scree-gencase (no geometry, no CUDA) and the shared libraries the
#                            GPU machine lacks (libtinyxml2; libgomp and libz as a precaution)
#   build-gpu/mpi/           a second scree-solver built with MPI (from build-gpu-mpi) and this
#                            machine's Open MPI packed by mpi_bundle.sh, for gpu_rank_tests
# Usage: bench/gpu/prepare.sh [build folder]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-gpu}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSCREE_SOLVER_ONLY=ON -DSCREE_WITH_MPI=OFF \
  "-DSCREE_TEST_DIRECTORIES=solver;gpu" > /tmp/scree-gpu-configure.log
cmake --build "$build" --target scree-solver gpu_parity_tests gpu_memory_tests \
  gpu_body_parity_tests gpu_validation_tests gpu_rank_tests scree-measure scree-validate-dem -j2
if command -v orterun > /dev/null; then
  cmake -S . -B "$build-mpi" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSCREE_SOLVER_ONLY=ON \
    -DSCREE_WITH_MPI=ON -DSCREE_TEST_DIRECTORIES=solver > /tmp/scree-gpu-mpi-configure.log
  cmake --build "$build-mpi" --target scree-solver -j2
  mkdir -p "$build/mpi"
  cp "$build-mpi/solver/scree-solver" "$build/mpi/scree-solver"
  bash bench/gpu/mpi_bundle.sh "$build/mpi"
fi
cmake -S . -B "$build-gencase" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSCREE_WITH_CUDA=OFF \
  -DSCREE_WITH_GEOMETRY=OFF -DSCREE_WITH_POSTPROC=OFF -DSCREE_TEST_DIRECTORIES=solver \
  > /tmp/scree-gpu-gencase-configure.log
cmake --build "$build-gencase" --target scree-gencase -j2
mkdir -p "$build/tools/lib"
cp "$build-gencase/gencase/scree-gencase" "$build/tools/"
for library in libtinyxml2.so.9 libmuparser.so.2 libgomp.so.1 libz.so.1; do
  cp -L "$(ldd "$build/tools/scree-gencase" "$build/solver/scree-solver" |
    awk -v name="$library" '$1 == name { print $3; exit }')" "$build/tools/lib/"
done
# The SPHERIC test 2 records for `validate.py --shared $build/shared` (they stay in ../shared; the
# copy travels in the ignored build folder only).
records=../shared/reference/dambreak3d_spheric2
if [ -d "$records" ]; then
  mkdir -p "$build/shared/reference/dambreak3d_spheric2"
  cp "$records"/*.dat "$build/shared/reference/dambreak3d_spheric2/"
fi
# Cases with meshes or debris need a gencase with the geometry libraries: build their case
# folders here (SCREE_GEOMETRY_BUILD: a full build folder, default build/) for
# `validate.py --prebuilt`, packed as $build/prebuilt.tar.xz (the lattices compress ~50x; the
# previews and surfaces, which the solver does not read, are left out). bench/gpu/suite.sh
# unpacks it into /tmp/prebuilt.
geometry_build=${SCREE_GEOMETRY_BUILD:-build}
if [ -x "$geometry_build/gencase/scree-gencase" ]; then
  rm -rf /tmp/scree-prebuilt && mkdir -p /tmp/scree-prebuilt
  python3 validation/validate.py --build "$geometry_build" --prepare-cases /tmp/scree-prebuilt/prebuilt \
    --cases cubes_dambreak,debrisflow --work /tmp/scree-prepare-cases > /dev/null
  find /tmp/scree-prebuilt -name "*.vtp" -delete -o -name "*.png" -delete
  tar -cJf "$build/prebuilt.tar.xz" -C /tmp/scree-prebuilt prebuilt
  # gpu_rank_tests' dam break with cubes (meshes): run.sh takes it from $build/cases.
  rm -rf "$build/cases/dambreak_bodies"
  "$geometry_build/gencase/scree-gencase" tests/distributed/dambreak_bodies.xml \
    "$build/cases/dambreak_bodies" --no-preview --quiet
  rm -f "$build/cases/dambreak_bodies/body_surfaces.vtp"
fi
du -sh "$build"
echo "carry '$build' (or the parts a script needs) and run: bench/gpu/run.sh $build, or bench/gpu/suite.sh $build"
