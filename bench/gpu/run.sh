#!/usr/bin/env bash
# One device call: GPU tests (parity, out of memory), then the SPHERIC 3D dam break benchmark at
# the given resolutions, then a table. Needs the folder made by bench/gpu/prepare.sh.
# Usage (on the GPU machine, from the repository root):
#   bench/gpu/run.sh [build folder]
# Environment:
#   OUT                 where the logs, the table and details.txt (every run.json and phase
#                       timing) go (default out/gpu-bench)
#   SCREE_BENCH_DPS     resolutions in m (default "0.01 0.006 0.004": ~1.1 M, 4.4 M, 13 M)
#   SCREE_BENCH_STEPS   steps per resolution, in the same order (default "200 150 100": no output
#                       frame falls inside the timed loop)
#   SCREE_BENCH_TESTS   0 skips the tests
#   SCREE_BENCH_VALIDATION  0 skips gpu_validation_tests (minutes) but runs the other tests
#   SCREE_BENCH_BASELINE  another scree-solver binary (e.g. one built at an earlier commit), or
#                       several separated by spaces: each resolution runs with them too, on the
#                       same case, for a before/after table (one is labelled "baseline", several
#                       by their file names)
#   SCREE_BENCH_RANK_TESTS  a Catch2 test spec for gpu_rank_tests (default all), e.g.
#                       "~*moving bodies*" leaves out its minutes-long case with bodies
#   SCREE_BENCH_SANITIZE  1 also runs two small parity tests (fluid, bodies) under
#                       compute-sanitizer memcheck
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
build=${1:-build-gpu}
bash bench/gpu/unpack_carry.sh "$build"
out=${OUT:-$PWD/out/gpu-bench}
mkdir -p "$out"
tools="$build/tools"
export LD_LIBRARY_PATH="$PWD/$tools/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
work=${SCREE_BENCH_WORK:-/tmp/scree-gpu-bench}
rm -rf "$work"
mkdir -p "$work/cases"
read -r -a dps <<< "${SCREE_BENCH_DPS:-0.01 0.006 0.004}"
read -r -a steps <<< "${SCREE_BENCH_STEPS:-200 150 100}"
status=0
rank_tests=()  # the gpu_rank_tests cases (SCREE_BENCH_RANK_TESTS)
[ -n "${SCREE_BENCH_RANK_TESTS:-}" ] && rank_tests=("$SCREE_BENCH_RANK_TESTS")

nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv,noheader |
  tee "$out/gpu.txt"
git log -1 --format='commit %H %cd' 2>/dev/null | tee -a "$out/gpu.txt"

missing=$(ldd "$build/solver/scree-solver" "$tools/scree-gencase" | grep "not found")
[ -n "$missing" ] && echo "missing shared libraries: $missing"

if [ "${SCREE_BENCH_TESTS:-1}" != 0 ]; then
  "$tools/scree-gencase" cases/dambreak3d/case.xml "$work/cases/dambreak3d" --dp 0.02 --quiet &&
    "$tools/scree-gencase" cases/hydrostatic2d/case.xml "$work/cases/hydrostatic2d" --quiet &&
    { # its cubes are meshes: prepare.sh builds it where gencase has the geometry libraries
      if [ -d "$build/cases/dambreak_bodies" ]; then
        rm -rf "$work/cases/dambreak_bodies" && cp -r "$build/cases/dambreak_bodies" "$work/cases/"
      else
        "$tools/scree-gencase" tests/distributed/dambreak_bodies.xml \
          "$work/cases/dambreak_bodies" --no-preview --quiet
      fi; } ||
    status=1
  for test in gpu_memory_tests gpu_body_parity_tests gpu_parity_tests; do
    echo "== $test"
    SCREE_GPU_CASES="$work/cases" "$build/tests/gpu/$test" --durations yes 2>&1 |
      tee "$out/$test.log" || status=1
  done
  # GPU ranks through the Open MPI carried in $build/mpi (carry.sh), or this machine's.
  if [ -e "$build/mpi/mpi.tar.xz" ]; then
    echo "== gpu_rank_tests"
    (source bench/gpu/mpi_tools.sh && prepare_mpi_tools "$build" "$work" &&
      SCREE_GPU_CASES="$work/cases" SCREE_GPU_RANK_SOLVER="$MPI_SOLVER" \
        "$MPI_RANK_TESTS" "${rank_tests[@]}" --durations yes) 2>&1 | tee "$out/gpu_rank_tests.log" || status=1
  elif [ -x "$build/tests/gpu/gpu_rank_tests" ]; then
    echo "== gpu_rank_tests"
    SCREE_GPU_CASES="$work/cases" "$build/tests/gpu/gpu_rank_tests" "${rank_tests[@]}" --durations yes 2>&1 |
      tee "$out/gpu_rank_tests.log" || status=1
  fi
  if [ "${SCREE_BENCH_VALIDATION:-1}" != 0 ]; then
    echo "== gpu_validation_tests (tests/validation with --backend gpu)"
    mkdir -p "$work/validation"
    (cd "$work/validation" && SCREE_SOURCE_DIR="$OLDPWD" SCREE_GENCASE="$OLDPWD/$tools/scree-gencase" \
      SCREE_SOLVER="$OLDPWD/$build/solver/scree-solver" "$OLDPWD/$build/tests/gpu/gpu_validation_tests" \
      --durations yes) 2>&1 | tee "$out/gpu_validation_tests.log" || status=1
  fi
  if [ "${SCREE_BENCH_SANITIZE:-0}" != 0 ]; then  # small cases under compute-sanitizer memcheck
    compute-sanitizer --tool memcheck --error-exitcode 9 "$build/tests/gpu/gpu_parity_tests" \
      "*the same particles are lost*" 2>&1 |
      tail -5 | tee "$out/memcheck.log" || status=1
    compute-sanitizer --tool memcheck --error-exitcode 9 "$build/tests/gpu/gpu_body_parity_tests" \
      "*two spheres*" 2>&1 | tail -5 | tee -a "$out/memcheck.log" || status=1
  fi
fi

: > "$out/table.txt"
: > "$out/details.txt"
for k in "${!dps[@]}"; do
  dp=${dps[$k]}
  count=${steps[$k]:-100}
  case_dir="$work/dambreak3d_$dp"
  echo "== dam break dp = $dp: $count steps"
  "$tools/scree-gencase" cases/dambreak3d/case.xml "$case_dir" --dp "$dp" --quiet || { status=1; continue; }
  read -r -a alternatives <<< "${SCREE_BENCH_BASELINE:-}"
  solvers=("${alternatives[@]}" "$build/solver/scree-solver")
  for solver in "${solvers[@]}"; do
  label=this
  if [ "$solver" != "$build/solver/scree-solver" ]; then
    label=$([ "${#alternatives[@]}" = 1 ] && echo baseline || basename "$solver")
  fi
  rm -rf "$work/run_$dp"
  SCREE_CUDA_PHASE_TIMES="$work/phases_$dp.txt" "$solver" "$case_dir" \
    "$work/run_$dp" --backend gpu --max-steps "$count" --quiet 2>&1 | tail -3 || status=1
  [ -f "$work/run_$dp/run.json" ] || { status=1; continue; }
  { echo "== dp $dp ($label) run.json"; cat "$work/run_$dp/run.json"; echo "== dp $dp phases";
    cat "$work/phases_$dp.txt"; } >> "$out/details.txt"
  shares=$(python3 bench/gpu/phase_shares.py "$work/phases_$dp.txt")
  python3 - "$dp" "$work/run_$dp/run.json" "$shares" "$label" >> "$out/table.txt" <<'PY'
import json, sys
dp, run_file, shares, label = sys.argv[1:5]
run = json.load(open(run_file))
print(f"{dp:>6} {run['particles_initial']:>10} {run['steps_this_run']:>5} {run['loop_seconds']:>8.3f} "
      f"{run['particle_steps_per_second']:>10.4g} {run['bytes_per_particle']:>6.1f}  "
      f"{label + ': ' if label != 'this' else ''}{shares}")
PY
  done
  rm -rf "$case_dir" "$work/run_$dp"
done

echo
echo "GPU: $(head -1 "$out/gpu.txt")"
printf "%6s %10s %5s %8s %10s %6s  %s\n" dp particles steps loop_s p-steps/s B/part "share of step time (CUDA events)"
cat "$out/table.txt"
exit $status
