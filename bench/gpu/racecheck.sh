#!/usr/bin/env bash
# compute-sanitizer on the GPU tests, one process per test case, several at once (issue 10): racecheck
# (shared-memory hazards) by default, or memcheck / synccheck / initcheck with SCREE_SANITIZER_TOOL.
# Each case gets SCREE_SANITIZER_LIMIT seconds (default 240); a case cut off by the limit is reported
# as such, not as clean. Needs the folder of bench/gpu/prepare.sh and the small cases that
# bench/gpu/run.sh builds (SCREE_GPU_CASES, built here when missing).
# SCREE_SANITIZER_CASES (an extended regular expression) keeps only the test cases whose names
# match it, e.g. to give the long ones a longer limit alone.
# Usage (GPU machine, repository root): bench/gpu/racecheck.sh [build folder]
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
build=${1:-build-gpu}
tool=${SCREE_SANITIZER_TOOL:-racecheck}
limit=${SCREE_SANITIZER_LIMIT:-240}
out=${OUT:-$PWD/out/gpu-sanitizer}/$tool
mkdir -p "$out"
export LD_LIBRARY_PATH="$PWD/$build/tools/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
cases=${SCREE_GPU_CASES:-/tmp/scree-sanitizer-cases}
if [ ! -d "$cases/dambreak3d" ]; then
  mkdir -p "$cases"
  "$build/tools/scree-gencase" cases/dambreak3d/case.xml "$cases/dambreak3d" --dp 0.02 --quiet
  "$build/tools/scree-gencase" cases/hydrostatic2d/case.xml "$cases/hydrostatic2d" --quiet
fi
export SCREE_GPU_CASES="$cases" OMP_NUM_THREADS=2
sanitizer=$(command -v compute-sanitizer || echo /usr/local/cuda/bin/compute-sanitizer)
pids=()
names=()
for test in gpu_parity_tests gpu_body_parity_tests gpu_memory_tests; do
  binary="$build/tests/gpu/$test"
  [ -x "$binary" ] || continue
  while IFS= read -r name; do
    [ -n "$name" ] || continue
    [[ -z "${SCREE_SANITIZER_CASES:-}" ]] || grep -qE "$SCREE_SANITIZER_CASES" <<< "$name" || continue
    # A comma separates test specs on Catch2's command line: match up to it, then a wildcard.
    [[ "$name" == *,* ]] && name="${name%%,*}*"
    log="$out/${test}__$(echo "$name" | tr -c 'A-Za-z0-9' '_' | cut -c1-60).log"
    timeout "$limit" "$sanitizer" --tool "$tool" --error-exitcode 9 "$binary" "$name" \
      > "$log" 2>&1 &
    pids+=($!)
    names+=("$test: $name")
  done < <("$binary" --list-test-names-only | grep -v '^$')
done
status=0
for k in "${!pids[@]}"; do
  wait "${pids[$k]}"
  code=$?
  case $code in
    0) verdict="clean" ;;
    9) verdict="ERRORS reported"; status=1 ;;
    124) verdict="cut off at ${limit} s (not finished)"; status=1 ;;
    *) verdict="exit $code"; status=1 ;;
  esac
  printf '%-40s %s\n' "$verdict" "${names[$k]}" | tee -a "$out/summary.txt"
done
grep -h "ERROR SUMMARY\|RACECHECK SUMMARY\|hazard" "$out"/*.log | sort | uniq -c | tee -a "$out/summary.txt"
exit $status
