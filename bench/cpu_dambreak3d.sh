#!/usr/bin/env bash
# CPU benchmark (issue 2): the 3D dam break (SPHERIC test 2 geometry) at about 100 k and 400 k
# particles, Symplectic, Wendland, h = 2 dp, CFL 0.2, Fourtakas 0.1 (the case defaults), run for a
# fixed number of steps. Prints particle-steps per second = all particles x steps / loop seconds,
# from each run's run.json.
# Usage: bench/cpu_dambreak3d.sh [steps] [threads]   (build first: cmake --build build)
# SCREE_BUILD_DIR: the build folder whose scree-solver runs (default build/); scree-gencase comes
# from it too, or from build/ when that folder has none (a solver-only build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SCREE_BUILD_DIR:-$root/build}"
gencase="$build/gencase/scree-gencase"
[ -x "$gencase" ] || gencase="$root/build/gencase/scree-gencase"
steps="${1:-40}"
threads="${2:-$(nproc)}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf '%-8s %10s %6s %9s %9s %16s %18s %11s\n' "dp (m)" "particles" "steps" "loop (s)" "cpu (s)" \
  "particle-steps/s" "per CPU-second" "bytes/part"
for dp in 0.025 0.014; do
  "$gencase" "$root/cases/dambreak3d/case.xml" "$work/case_$dp" --dp "$dp" --quiet
  "$build/solver/scree-solver" "$work/case_$dp" "$work/out_$dp" --quiet --threads "$threads" \
    --max-steps "$steps" 2>/dev/null || true
  python3 - "$work/out_$dp/run.json" "$dp" <<'PY'
import json, sys
run = json.load(open(sys.argv[1]))
steps = run['steps_this_run']
per_cpu = run['particles_initial'] * steps / run['cpu_seconds']
print(f"{sys.argv[2]:<8} {run['particles_initial']:>10} {steps:>6} {run['loop_seconds']:>9.2f} "
      f"{run['cpu_seconds']:>9.2f} {run['particle_steps_per_second']:>16.3e} {per_cpu:>18.3e} "
      f"{run['bytes_per_particle']:>11.0f}")
PY
done
echo "load average: $(cut -d" " -f1-3 /proc/loadavg)"
echo "solver: $build/solver/scree-solver"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), threads $threads, $(date -u +%Y-%m-%d)"
