#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer (SCREE_SANITIZE, GCC) and runs the
# unit and parity tests under them. docs/reliability.md says what is covered and what it costs.
#
#   scripts/sanitize.sh [--all] [ctest arguments...]
#     default  the solver subset: solver io (frames, parameters, bodies, materials), physics,
#              neighbours, integrators, restart, signals (tests/solver), SIGKILL/restart and disk
#              checks (tests/crash) and the fuzz corpus replay of the io parsers (tests/fuzz):
#              no CGAL, OpenVDB or VTK to compile, so it fits in CI
#     --all    every test folder with geometry, gencase and postproc (much longer to build)
# Build folder: $SCREE_ASAN_BUILD_DIR, default build-asan (build-asan-all with --all).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
all=0
if [[ "${1:-}" == "--all" ]]; then
  all=1
  shift
fi
export CCACHE_DIR="${CCACHE_DIR:-$root/.cache/ccache}"
if [[ $all == 1 ]]; then
  build="${SCREE_ASAN_BUILD_DIR:-$root/build-asan-all}"
  options=(-DSCREE_TEST_DIRECTORIES=)
else
  build="${SCREE_ASAN_BUILD_DIR:-$root/build-asan}"
  options=(-DSCREE_SOLVER_ONLY=ON "-DSCREE_TEST_DIRECTORIES=solver;crash;fuzz")
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCREE_SANITIZE=ON \
  -DSCREE_WITH_CUDA=OFF "${options[@]}"
cmake --build "$build" -j "$(nproc)"
cd "$build"
# Leaks, use after free, overflows and undefined behaviour all fail the test that caused them.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --output-on-failure -L "unit|parity" "$@"
