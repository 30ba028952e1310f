#!/usr/bin/env bash
# Nsight Compute on the two interaction passes of the SPHERIC dam break: the hardware counters of
# one launch of each (rates_kernel, then corrector_kernel) after two warm-up steps, with every
# section (`--set full`: DRAM, L2 and L1 bytes, instruction mix, issue stalls, occupancy, and the
# source lines that stall most, from the build's -lineinfo). This is what the roofline of
# docs/benchmarks.md needs measured instead of counted by hand. ncu replays each profiled launch
# once per counter pass, so a profiled step takes seconds; the timings of run.sh are not made here.
# Usage (GPU machine, repository root): bench/gpu/profile.sh [build folder]
# Environment: OUT (default out/gpu-profile); SCREE_PROFILE_DPS (default "0.006 0.004");
#   SCREE_PROFILE_SOLVERS (default this build's scree-solver; several, separated by spaces, are
#   each profiled on the same case, labelled by file name); SCREE_PROFILE_LIMIT (seconds per
#   profiled run, default 240).
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
build=${1:-build-gpu}
bash bench/gpu/unpack_carry.sh "$build"
out=${OUT:-$PWD/out/gpu-profile}
mkdir -p "$out"
export LD_LIBRARY_PATH="$PWD/$build/tools/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
work=${SCREE_PROFILE_WORK:-/tmp/scree-gpu-profile}
mkdir -p "$work"
ncu=$(command -v ncu || find /usr/local/cuda/bin /opt/nvidia -name ncu -type f 2> /dev/null | head -1)
[ -n "$ncu" ] || { echo "no ncu (Nsight Compute) on this machine"; exit 1; }
"$ncu" --version | tail -1 | tee "$out/ncu_version.txt"
read -r -a dps <<< "${SCREE_PROFILE_DPS:-0.006 0.004}"
read -r -a solvers <<< "${SCREE_PROFILE_SOLVERS:-$build/solver/scree-solver}"
status=0
for dp in "${dps[@]}"; do
  case_dir="$work/dambreak3d_$dp"
  "$build/tools/scree-gencase" cases/dambreak3d/case.xml "$case_dir" --dp "$dp" --quiet ||
    { status=1; continue; }
  for solver in "${solvers[@]}"; do
    label=$(basename "$solver")
    report="$out/${label}_dp${dp}.txt"
    echo "== $label, dp $dp"
    rm -rf "$work/run"
    # Launches per symplectic step: rates_kernel, then corrector_kernel. Skip two steps' worth.
    timeout "${SCREE_PROFILE_LIMIT:-240}" "$ncu" --clock-control none --set full \
      --kernel-name regex:"rates_kernel|corrector_kernel" --launch-skip 4 --launch-count 2 \
      --print-summary none "$solver" "$case_dir" "$work/run" --backend gpu --max-steps 4 --quiet \
      > "$report" 2>&1 || { echo "ncu exit $? (see $report)"; status=1; }
    # The lines a roofline reads, per kernel.
    grep -E "Context [0-9]+, Stream|Duration|DRAM Throughput|Memory Throughput|L1/TEX Hit Rate|L2 Hit Rate|Executed Ipc Active|Achieved Occupancy|Registers Per Thread|Compute \(SM\) Throughput|No Eligible|Issued Warp Per Scheduler" \
      "$report" | head -60
  done
  rm -rf "$case_dir" "$work/run"
done
exit $status
