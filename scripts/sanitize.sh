#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer (SCREE_SANITIZE, GCC) and runs the
# unit and parity tests under them. docs/reliability.md says what is covered and what it costs.
#
#   scripts/sanitize.sh [--all] [ctest arguments...]
#     default  the solver subset: solver io (frames, parameters, bodies, materials), physics,
#              neighbours, integrators, restart, signals (tests/solver), SIGKILL/restart and disk
#              checks (tests/crash), the fuzz corpus replay of the io parsers (tests/fuzz) and
#              the MPI exchange on three ranks (tests/distributed):
#              no CGAL, OpenVDB or VTK to compile (a quick check)
#     --all    every test folder with geometry, gencase and postproc: what CI runs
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
  options=(-DSCREE_SOLVER_ONLY=ON "-DSCREE_TEST_DIRECTORIES=solver;crash;fuzz;distributed")
fi
# -g1: line tables for the reports' stack traces without the full debug information, which
# takes 40-55 % longer to compile (openmp_backend.cpp 84 s with -g, 52 s with -g1, under ASan).
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCREE_SANITIZE=ON \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
  -DSCREE_WITH_CUDA=OFF "${options[@]}"
cmake --build "$build" -j "$(nproc)"
cd "$build"
# Leaks, use after free, overflows and undefined behaviour all fail the test that caused them.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# rank_count_tests (minutes of MPI runs of the whole solver) stays out: the exchange is covered by
# mpi_exchange_tests, the solver's halo bookkeeping by every run on one rank.
ctest --output-on-failure -L "unit|parity" -E rank_count_tests "$@"
