#!/usr/bin/env bash
# Everything the GPU machine is needed for, in one device call (machines are scarce): first, at
# once, the GPU tests (bench/gpu/run.sh without benchmark), compute-sanitizer per test case
# (bench/gpu/racecheck.sh: racecheck and memcheck) and the buoyancy scene at fine resolutions
# (scree-validate-dem); then, alone on the card so the timings hold, the SPHERIC dam-break
# benchmark (bench/gpu/run.sh, with the carried baseline solver beside it) and the bodies
# benchmark (bench/gpu/bodies.sh); then the GPU validation runs (validation/validate.py --gpu)
# until SCREE_SUITE_VALIDATION_SECONDS. Each part writes under $OUT as it goes, so a call cut
# short keeps what finished: since the device tool brings back at most 8 files, the logs of the
# parts ($OUT/logs/<part>.txt) and everything else (records, details) go into
# $OUT/results.tar.gz, packed again after each part; at the end the packed folders are removed.
# Usage (GPU machine, repository root): bench/gpu/suite.sh [build folder]
# Environment: OUT; SCREE_SUITE_TESTS (0: skip the GPU tests, e.g. when run.sh ran them in an
#   earlier call); SCREE_SUITE_SANITIZERS (default "racecheck memcheck"; " " for none);
#   SCREE_SANITIZER_LIMIT (seconds per test case, default 200); SCREE_SUITE_SIDES (buoyancy cube
#   sides, default 12,16,20; " " skips it); SCREE_SUITE_DPS / SCREE_SUITE_STEPS (dam-break
#   benchmark, default "0.006 0.004" / "150 100"; " " skips it); SCREE_SUITE_BODIES (0 skips the
#   bodies benchmark); SCREE_SUITE_PROFILE (1: Nsight Compute on the interaction passes,
#   bench/gpu/profile.sh, after the benchmarks); SCREE_SUITE_CASES (validate.py --cases, default the 2D cases, cubes and
#   debris flow); SCREE_SUITE_VALIDATION_SECONDS (default 240; 0 skips the validation);
#   SCREE_SUITE_RESOLUTIONS (validate.py --resolutions, e.g. "dp 0.005": a case in parts) and
#   SCREE_SUITE_RECORDS (a folder of earlier records, e.g. validation/records/gpu/results, copied
#   into the results first: a self-convergence case measures against the finest of them all);
#   SCREE_SUITE_VARIANTS ("none": --no-variants, "only": --variants-only; default both).
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
build=${1:-build-gpu}
bash bench/gpu/unpack_carry.sh "$build"
out=${OUT:-$PWD/out/gpu-suite}
logs=$out/logs  # each part's log (the call's output shows their ends)
mkdir -p "$logs"
export LD_LIBRARY_PATH="$PWD/$build/tools/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
cases=/tmp/scree-suite-cases
mkdir -p "$cases"
"$build/tools/scree-gencase" cases/dambreak3d/case.xml "$cases/dambreak3d" --dp 0.02 --quiet
"$build/tools/scree-gencase" cases/hydrostatic2d/case.xml "$cases/hydrostatic2d" --quiet
start=$(date +%s)
stamp() { echo "[$(($(date +%s) - start)) s] $*"; }
# The folders under $OUT into one archive (written aside, then renamed: never half a file).
pack() {
  local folders=()
  for folder in "$out"/*/; do [ -d "$folder" ] && folders+=("$(basename "$folder")"); done
  [ "${#folders[@]}" -gt 0 ] || return 0
  local packed
  packed=$(mktemp "$out/.results.XXXXXX") &&
    tar -czf "$packed" -C "$out" "${folders[@]}" && mv "$packed" "$out/results.tar.gz"
}
finish() {
  stamp "done"
  pack && for folder in "$out"/*/; do rm -rf "$folder"; done
  exit 0
}

stamp "tests, sanitizers and buoyancy at once"
tests=
if [ "${SCREE_SUITE_TESTS:-1}" != 0 ]; then
  (SCREE_BENCH_VALIDATION=0 SCREE_BENCH_DPS=" " SCREE_BENCH_WORK=/tmp/scree-suite-tests \
    OUT="$out/tests" OMP_NUM_THREADS=4 bench/gpu/run.sh "$build" > "$logs/tests.txt" 2>&1) &
  tests=$!
fi
sanitizers=()
for tool in ${SCREE_SUITE_SANITIZERS:-racecheck memcheck}; do
  (SCREE_SANITIZER_TOOL=$tool SCREE_GPU_CASES="$cases" \
    SCREE_SANITIZER_LIMIT=${SCREE_SANITIZER_LIMIT:-200} OUT="$out/sanitizer" \
    bench/gpu/racecheck.sh "$build" > "$logs/$tool.txt" 2>&1) &
  sanitizers+=("$tool:$!")
done
buoyancy=
sides=${SCREE_SUITE_SIDES:-12,16,20}
if [ -n "${sides// /}" ]; then
  ("$build/validation/dem/scree-validate-dem" --case buoyancy --backend gpu \
    --buoyancy-sides "$sides" --output "$out/dem" > "$logs/buoyancy.txt" 2>&1) &
  buoyancy=$!
fi
if [ -n "$tests" ]; then
  wait $tests; stamp "tests done (exit $?)"
  grep -E "test cases|assertions|FAILED|skipped|^== " "$logs/tests.txt"
fi
if [ -n "$buoyancy" ]; then
  wait $buoyancy; stamp "buoyancy done (exit $?)"
  grep -E "buoyancy" "$logs/buoyancy.txt"
fi
for entry in "${sanitizers[@]}"; do
  wait "${entry#*:}"; stamp "${entry%%:*} done (exit $?)"
  tail -12 "$logs/${entry%%:*}.txt"
done
pack

# The baseline solvers carried by bench/gpu/carry.sh run beside this one in the dam-break
# benchmark, and in the bodies benchmark when there is one.
if [ -z "${SCREE_BENCH_BASELINE:-}" ] && compgen -G "$build/baseline/*.xz" > /dev/null; then
  mkdir -p /tmp/scree-baselines
  for packed in "$build"/baseline/*.xz; do
    solver=/tmp/scree-baselines/$(basename "$packed" .xz)
    python3 -c "import lzma, shutil, sys; shutil.copyfileobj(lzma.open(sys.argv[1]), open(sys.argv[2], 'wb'))" \
      "$packed" "$solver" && chmod +x "$solver" &&
      SCREE_BENCH_BASELINE="${SCREE_BENCH_BASELINE:+$SCREE_BENCH_BASELINE }$solver"
  done
  export SCREE_BENCH_BASELINE
fi
bodies_baseline=
[[ "${SCREE_BENCH_BASELINE:-}" == *" "* ]] || bodies_baseline=${SCREE_BENCH_BASELINE:-}
dps=${SCREE_SUITE_DPS:-0.006 0.004}
if [ -n "${dps// /}" ]; then
  stamp "dam-break benchmark"
  SCREE_BENCH_TESTS=0 SCREE_BENCH_DPS="$dps" SCREE_BENCH_STEPS="${SCREE_SUITE_STEPS:-150 100}" \
    OUT="$out/dambreak" bench/gpu/run.sh "$build" > "$logs/dambreak.txt" 2>&1
  tail -8 "$logs/dambreak.txt"
  pack
fi
if [ "${SCREE_SUITE_BODIES:-1}" != 0 ]; then
  stamp "bodies benchmark"
  SCREE_BENCH_BASELINE=$bodies_baseline OUT="$out/bodies" bench/gpu/bodies.sh "$build" 100 \
    > "$logs/bodies.txt" 2>&1
  tail -7 "$logs/bodies.txt"
  pack
fi

if [ "${SCREE_SUITE_PROFILE:-0}" = 1 ]; then
  stamp "Nsight Compute profile"
  OUT="$out/profile" bench/gpu/profile.sh "$build" > "$logs/profile.txt" 2>&1
  tail -30 "$logs/profile.txt"
  pack
fi
[ "${SCREE_SUITE_VALIDATION_SECONDS:-240}" = 0 ] && finish
stamp "validation"
[ -f "$build/prebuilt.tar.xz" ] &&
  python3 -c "import sys, tarfile; tarfile.open(sys.argv[1]).extractall('/tmp')" "$build/prebuilt.tar.xz"
# The last lines of each run's solver log (its progress: steps/s, DEM sub-steps), kept beside
# the records.
keep_logs() {
  local log
  mkdir -p "$out/validation/logs"
  for log in /tmp/scree-suite-validation/runs/*/solver.log; do
    [ -e "$log" ] && tail -40 "$log" > "$out/validation/logs/$(basename "$(dirname "$log")").txt"
  done
  return 0
}
# The records so far are packed every minute, in case the call itself is cut short.
(while [ ! -e "$out/.validation-done" ]; do
  for _ in $(seq 12); do [ -e "$out/.validation-done" ] && break; sleep 5; done
  keep_logs
  pack
done) &
packer=$!
mkdir -p "$out/validation/results"
[ -n "${SCREE_SUITE_RECORDS:-}" ] && cp "$SCREE_SUITE_RECORDS"/*.json "$out/validation/results/"
validate_options=()  # --resolutions, variants
[ -n "${SCREE_SUITE_RESOLUTIONS:-}" ] && validate_options=(--resolutions "$SCREE_SUITE_RESOLUTIONS")
case "${SCREE_SUITE_VARIANTS:-}" in
  none) validate_options+=(--no-variants) ;;
  only) validate_options+=(--variants-only) ;;
esac
timeout "${SCREE_SUITE_VALIDATION_SECONDS:-240}" python3 validation/validate.py --gpu --build "$build" \
  --work /tmp/scree-suite-validation --results "$out/validation/results" --shared "$build/shared" \
  --prebuilt /tmp/prebuilt --no-dem \
  --cases "${SCREE_SUITE_CASES:-dambreak2d,hydrostatic2d,taylor_green,rotating_patch,cubes_dambreak,debrisflow}" \
  "${validate_options[@]}" \
  > "$logs/validation.txt" 2>&1
stamp "validation done (exit $?)"
touch "$out/.validation-done" && wait "$packer"
rm -f "$out/.validation-done"
grep -E "pass|FAIL|variant|skipped" "$logs/validation.txt" | tail -30
finish
