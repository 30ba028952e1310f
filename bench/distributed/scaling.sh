#!/usr/bin/env bash
# Strong and weak scaling of the MPI domain decomposition on CPU ranks (docs/distributed.md),
# cases/dambreak3d (SPHERIC test 2), one OpenMP thread per rank, printed as a table for
# docs/benchmarks.md. Strong: the same case (dp 0.02, 0.18 M particles) on 1 .. R ranks. Weak:
# about the same particles per rank, dp shrunk by R^(1/3). Ranks beyond the machine's cores
# share them (--oversubscribe): such rows check the mechanics, not the speed.
# Usage: bench/distributed/scaling.sh [build folder (build)] [largest rank count (nproc)]
# Environment: SCREE_SCALING_STEPS (default 60), SCREE_SCALING_WORK (default /tmp/scree-scaling).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
largest=${2:-$(nproc)}
steps=${SCREE_SCALING_STEPS:-60}
work=${SCREE_SCALING_WORK:-/tmp/scree-scaling}
gencase="$build/gencase/scree-gencase"
solver="$build/solver/scree-solver"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$work"
mkdir -p "$work"

field() {  # field <run.json> <key>
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"
}

run() {  # run <case> <ranks> <output>
  local launcher=()
  [ "$2" -gt 1 ] && launcher=(mpirun --oversubscribe -np "$2")
  "${launcher[@]}" "$solver" "$1" "$3" --backend cpu --threads 1 --quiet --max-steps "$steps" \
    > "$3.log" 2>&1
}

printf '%-6s %5s %9s %10s %8s %14s %14s %10s\n' scaling ranks dp particles loop_s \
  particle-steps/s per_rank efficiency
base_rate=""
for ranks in $(seq 1 "$largest"); do
  case_folder="$work/strong_case"
  [ -d "$case_folder" ] || "$gencase" cases/dambreak3d/case.xml "$case_folder" --dp 0.02 --quiet
  run "$case_folder" "$ranks" "$work/strong_$ranks"
  rate=$(field "$work/strong_$ranks/run.json" particle_steps_per_second)
  [ -z "$base_rate" ] && base_rate=$rate
  python3 - "$ranks" "$rate" "$base_rate" "$work/strong_$ranks/run.json" <<'PY'
import json, sys
ranks, rate, base = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
run = json.load(open(sys.argv[4]))
print(f"{'strong':<6} {ranks:5d} {0.02:9.4f} {run['particles_initial']:10d} "
      f"{run['loop_seconds']:8.1f} {rate:14.4g} {rate / ranks:14.4g} {rate / (ranks * base):10.2f}")
PY
done
weak_base=""
for ranks in $(seq 1 "$largest"); do
  dp=$(python3 -c "print(round(0.025 / $ranks ** (1 / 3), 5))")
  case_folder="$work/weak_case_$ranks"
  "$gencase" cases/dambreak3d/case.xml "$case_folder" --dp "$dp" --quiet
  run "$case_folder" "$ranks" "$work/weak_$ranks"
  rate=$(field "$work/weak_$ranks/run.json" particle_steps_per_second)
  [ -z "$weak_base" ] && weak_base=$rate
  python3 - "$ranks" "$rate" "$weak_base" "$work/weak_$ranks/run.json" "$dp" <<'PY'
import json, sys
ranks, rate, base, dp = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[5])
run = json.load(open(sys.argv[4]))
print(f"{'weak':<6} {ranks:5d} {dp:9.4f} {run['particles_initial']:10d} "
      f"{run['loop_seconds']:8.1f} {rate:14.4g} {rate / ranks:14.4g} {rate / (ranks * base):10.2f}")
PY
done
echo "($(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p' | head -1), $steps steps, $(git log -1 --format=%h 2>/dev/null))"
