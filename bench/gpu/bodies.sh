#!/usr/bin/env bash
# One device call (issue 6): the overhead of rigid bodies and DCDEM contacts on the GPU. Runs the
# SPHERIC test 2 dam break at dp = 0.004 (12,967,448 particles of fluid and walls) without bodies
# and with the ~10,000 granite rocks of bench/gpu/dambreak3d_debris.xml (the same fluid and walls
# plus the rocks' particles), the same number of steps from t = 0, and prints a table.
# The case with rocks is built on the CPU machine (debris needs the geometry build) and packed:
#   build/gencase/scree-gencase bench/gpu/dambreak3d_debris.xml /tmp/debris_case
#   bench/gpu/pack_case.sh /tmp/debris_case build-gpu/bodies/dambreak3d_debris
# Usage (GPU machine, repository root): bench/gpu/bodies.sh [build folder] [steps]
# Environment: OUT (logs and table, default out/gpu-bodies), SCREE_BENCH_WORK (scratch),
#   SCREE_BENCH_BASELINE (another scree-solver, e.g. built at an earlier commit: the case with rocks
#   runs with it too, as with_bodies_baseline).
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-gpu}
steps=${2:-100}
out=${OUT:-$PWD/out/gpu-bodies}
work=${SCREE_BENCH_WORK:-/tmp/scree-gpu-bodies}
packed="$build/bodies/dambreak3d_debris"
export LD_LIBRARY_PATH="$PWD/$build/tools/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
mkdir -p "$out"
rm -rf "$work"
mkdir -p "$work"
status=0
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"

# Unpack the case with rocks (Python's lzma: the GPU machine may have no xz tool).
mkdir -p "$work/with_bodies"
python3 - "$packed" "$work/with_bodies" <<'PY' || status=1
import glob, lzma, os, shutil, sys
packed, target_dir = sys.argv[1:3]
for path in glob.glob(os.path.join(packed, "*")):
    name = os.path.basename(path)
    if name.endswith(".xz"):
        with lzma.open(path) as source, open(os.path.join(target_dir, name[:-3]), "wb") as target:
            shutil.copyfileobj(source, target, 1 << 24)
    else:
        shutil.copy(path, target_dir)
PY
"$build/tools/scree-gencase" cases/dambreak3d/case.xml "$work/without_bodies" --dp 0.004 --quiet ||
  status=1

: > "$out/table.txt"
labels=(without_bodies with_bodies)
[ -n "${SCREE_BENCH_BASELINE:-}" ] && labels+=(with_bodies_baseline)
for label in "${labels[@]}"; do
  echo "== $label: $steps steps"
  solver="$build/solver/scree-solver"
  case_dir="$work/$label"
  if [ "$label" = with_bodies_baseline ]; then
    solver=$SCREE_BENCH_BASELINE
    case_dir="$work/with_bodies"
  fi
  SCREE_CUDA_PHASE_TIMES="$work/phases_$label.txt" "$solver" \
    "$case_dir" "$work/run_$label" --backend gpu --max-steps "$steps" --quiet 2>&1 |
    tail -3 | tee "$out/$label.log" || status=1
  [ -f "$work/run_$label/run.json" ] || { status=1; continue; }
  cp "$work/run_$label/run.json" "$out/run_$label.json"
  cp "$work/phases_$label.txt" "$out/phases_$label.txt"
  bodies=$(grep -c '^\[body' "$case_dir/bodies.txt" 2>/dev/null || true)
  shares=$(python3 bench/gpu/phase_shares.py "$out/phases_$label.txt")
  python3 - "$label" "$out/run_$label.json" "$shares" "${bodies:-0}" >> "$out/table.txt" <<'PY'
import json, sys
label, run_file, shares, bodies = sys.argv[1:5]
run = json.load(open(run_file))
steps = run["steps_this_run"]
print(f"{label:<15} {run['particles_initial']:>10} {bodies:>6} {steps:>5} "
      f"{run['loop_seconds']:>8.3f} {1e3 * run['loop_seconds'] / steps:>8.2f} "
      f"{run['dt']['mean']:>10.4g} {run['particle_steps_per_second']:>10.4g} "
      f"{run['bytes_per_particle']:>6.1f}  {shares}")
PY
done
echo
echo "GPU: $(head -1 "$out/gpu.txt")"
printf "%-15s %10s %6s %5s %8s %8s %10s %10s %6s  %s\n" case particles bodies steps loop_s ms/step \
  dt_mean p-steps/s B/part "share of step time (CUDA events)"
cat "$out/table.txt"
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
try:
    runs = {k: json.load(open(f"{out}/run_{k}.json")) for k in ("without_bodies", "with_bodies")}
except OSError:
    sys.exit(0)
per_step = {k: r["loop_seconds"] / r["steps_this_run"] for k, r in runs.items()}
per_time = {k: r["loop_seconds"] / r["simulated_time"] for k, r in runs.items()}
print(f"overhead of the bodies per step: {100 * (per_step['with_bodies'] / per_step['without_bodies'] - 1):.1f} %")
print(f"overhead per simulated second: {100 * (per_time['with_bodies'] / per_time['without_bodies'] - 1):.1f} %")
PY
exit $status
