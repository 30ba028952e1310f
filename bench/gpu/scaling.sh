#!/usr/bin/env bash
# Weak scaling of GPU ranks (docs/distributed.md): the SPHERIC 3D dam break (cases/dambreak3d) at
# the dp that gives about P particles per rank (P = SCREE_SCALING_PER_RANK, default 5e7), on
# 1, 2, 4 and 8 ranks, one GPU each (mpirun; the ranks of a host take its devices in turn), for
# SCREE_SCALING_STEPS steps (default 100). Prints a table for docs/benchmarks.md: ranks, dp,
# particles, loop seconds, particle-steps/s, per rank, efficiency (rate / (ranks x rate on one
# rank)) and device bytes per particle; each row goes to $OUT/scaling.txt as it is measured.
# Runs with more ranks than GPUs share the cards: such rows check the mechanics, not the speed.
# Usage (repository root): bench/gpu/scaling.sh [build folder (build-gpu-carry)]
#   The folder of bench/gpu/prepare.sh or carry.sh (gencase in tools/, the MPI solver and Open
#   MPI in mpi/), or a plain build folder (gencase/, solver/ built with MPI, this machine's
#   mpirun).
# Environment: SCREE_SCALING_RANKS (default "1 2 4 8"), SCREE_SCALING_PER_RANK,
#   SCREE_SCALING_STEPS, SCREE_SCALING_BACKEND (default gpu; cpu checks the script on a machine
#   without a GPU), SCREE_SCALING_WORK (default /tmp/scree-gpu-scaling; each case and run is
#   removed once measured: the 8-rank case is about 19 GB).
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
build=${1:-build-gpu-carry}
read -r -a rank_counts <<< "${SCREE_SCALING_RANKS:-1 2 4 8}"
per_rank=${SCREE_SCALING_PER_RANK:-5e7}
steps=${SCREE_SCALING_STEPS:-100}
backend=${SCREE_SCALING_BACKEND:-gpu}
work=${SCREE_SCALING_WORK:-/tmp/scree-gpu-scaling}
out=${OUT:-$PWD/out/gpu-scaling}
mkdir -p "$out" "$work"
[ -x bench/gpu/unpack_carry.sh ] && bash bench/gpu/unpack_carry.sh "$build"

if [ -x "$build/tools/scree-gencase" ]; then
  gencase="$build/tools/scree-gencase"
  export LD_LIBRARY_PATH="$PWD/$build/tools/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
else
  gencase="$build/gencase/scree-gencase"
fi
if [ -e "$build/mpi/mpi.tar.xz" ]; then
  source bench/gpu/mpi_tools.sh
  prepare_mpi_tools "$build" "$work" || exit 1
  solver=$MPI_SOLVER
  launcher=$SCREE_MPIEXEC
else
  solver="$build/solver/scree-solver"
  launcher=mpirun
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

if [ "$backend" = gpu ]; then
  nvidia-smi --query-gpu=index,name,memory.total --format=csv,noheader | tee "$out/gpus.txt"
fi
git log -1 --format='commit %H %cd' 2> /dev/null | tee "$out/commit.txt"

# The dp of cases/dambreak3d for about `particles` particles: fluid ~ 0.657 dp^-3 and walls
# ~ 39.1 dp^-2, fitted to gencase's 179,836 particles at dp 0.02 m and 1,047,844 at 0.01 m.
dp_for() {
  python3 - "$1" << 'PY'
import sys
target = float(sys.argv[1])
low, high = 1e-4, 0.1
for _ in range(100):
    dp = (low * high) ** 0.5
    if 0.657 / dp**3 + 39.08 / dp**2 > target:
        low = dp
    else:
        high = dp
print(f"{dp:.6g}")
PY
}

header=$(printf '%5s %9s %11s %8s %14s %14s %10s %9s' ranks dp particles loop_s \
  particle-steps/s per_rank efficiency B/particle)
echo "$header" | tee "$out/scaling.txt"
base_rate=""
status=0
for ranks in "${rank_counts[@]}"; do
  dp=$(dp_for "$(python3 -c "print($per_rank * $ranks)")")
  case_folder="$work/case_$ranks"
  output="$work/run_$ranks"
  rm -rf "$case_folder" "$output"
  start=$(date +%s)
  if ! "$gencase" cases/dambreak3d/case.xml "$case_folder" --dp "$dp" --no-preview --quiet \
    > "$out/gencase_$ranks.log" 2>&1; then
    echo "gencase at dp $dp failed: $out/gencase_$ranks.log"
    status=1
    continue
  fi
  echo "[$ranks ranks: case of dp $dp made in $(($(date +%s) - start)) s]" >&2
  command=("$solver" "$case_folder" "$output" --backend "$backend" --quiet --max-steps "$steps")
  [ "$backend" = cpu ] && command+=(--threads 1)
  [ "$ranks" -gt 1 ] && command=("$launcher" --oversubscribe -np "$ranks" "${command[@]}")
  if ! "${command[@]}" > "$out/run_$ranks.log" 2>&1; then
    echo "$ranks ranks: the run failed: $out/run_$ranks.log"
    tail -5 "$out/run_$ranks.log"
    status=1
    rm -rf "$case_folder" "$output"
    continue
  fi
  cp "$output/run.json" "$out/run_$ranks.json"
  row=$(python3 - "$ranks" "$dp" "$output/run.json" "${base_rate:-0}" << 'PY'
import json, sys
ranks, dp, base = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[4])
run = json.load(open(sys.argv[3]))
rate = run["particle_steps_per_second"]
efficiency = rate / (ranks * base) if base > 0 else 1.0
print(f"{ranks:5d} {dp:9.5f} {run['particles_initial']:11d} {run['loop_seconds']:8.2f} "
      f"{rate:14.4g} {rate / ranks:14.4g} {efficiency:10.2f} "
      f"{run.get('bytes_per_particle', 0):9.1f}")
PY
  )
  echo "$row" | tee -a "$out/scaling.txt"
  if [ -z "$base_rate" ] && [ "$ranks" = 1 ]; then
    base_rate=$(python3 -c "import json; print(json.load(open('$output/run.json'))['particle_steps_per_second'])")
  fi
  rm -rf "$case_folder" "$output"
done
exit $status
