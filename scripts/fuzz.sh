#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (ASan + UBSan + coverage) and runs each
# for a bounded time. docs/reliability.md records the runs and what they found.
#
#   scripts/fuzz.sh [--ci] [--seconds N] [--merge] [TARGET...]
#     --ci         the short CI run: every target but fuzz_mesh (CGAL takes minutes to compile
#                  instrumented), 20 s each unless --seconds says otherwise
#     --seconds N  time per target (default 600, or 20 with --ci)
#     --merge      add the new inputs that raise coverage to tests/fuzz/corpus/<target>/
#                  (minimized with libFuzzer's -merge=1); otherwise the corpus grows only in
#                  the build folder
#     TARGET...    case_xml materials_xml grain_size_csv case_parameters body_table
#                  material_table frame mesh_import mesh
#                  (default: all that were built)
# Exit status 1 when any target crashed, leaked or hit a sanitizer on an input that does it again
# when replayed alone; the input is left in BUILD/fuzz-findings/<target>/ (turn it into a
# regression test: tests/fuzz/regressions/). A failure that its input does not repeat alone is
# printed (with the sanitizer's summary) but does not fail the run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SCREE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
ci=0
seconds=""
merge=0
targets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --ci) ci=1 ;;
    --seconds) seconds="$2"; shift ;;
    --merge) merge=1 ;;
    -h|--help) sed -n 2,17p "${BASH_SOURCE[0]}"; exit 0 ;;
    *) targets+=("$1") ;;
  esac
  shift
done
if [[ -z "$seconds" ]]; then seconds=$([[ $ci == 1 ]] && echo 20 || echo 600); fi

# clang and its libFuzzer runtime (Debian 12: clang, libclang-rt-14-dev), besides install-deps.sh.
"$root/scripts/install-deps.sh" > /dev/null
missing=()
for package in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  SUDO=""
  [[ "$(id -u)" -ne 0 ]] && SUDO="sudo"
  echo "fuzz.sh: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

export CCACHE_DIR="${CCACHE_DIR:-$root/.cache/ccache}"
mkdir -p "$build"  # its configure log goes inside, not beside the checkout's files
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSCREE_FUZZ=ON \
  -DSCREE_WITH_GEOMETRY=OFF -DSCREE_WITH_POSTPROC=OFF -DSCREE_WITH_CUDA=OFF \
  -DSCREE_TEST_DIRECTORIES=fuzz > "$build/configure.log" || { cat "$build/configure.log"; exit 1; }
if [[ $ci == 1 ]]; then
  cmake --build "$build" --target scree_fuzz_ci_targets -j "$(nproc)"
else
  cmake --build "$build" --target scree_fuzz_targets -j "$(nproc)"
fi
if [[ ${#targets[@]} -eq 0 ]]; then
  read -r -a targets < "$build/tests/fuzz/fuzz_targets.txt"
fi

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan_suppressions.txt"
failed=0
printf '%-16s %12s %10s %8s %s\n' target executions exec/s corpus result
for target in "${targets[@]}"; do
  [[ $ci == 1 && $target == mesh ]] && continue
  executable="$build/tests/fuzz/fuzz_$target"
  if [[ ! -x "$executable" ]]; then
    echo "fuzz_$target was not built" >&2; failed=1; continue
  fi
  corpus="$build/fuzz-corpus/$target"
  findings="$build/fuzz-findings/$target"
  mkdir -p "$corpus" "$findings"
  log="$build/fuzz-$target.log"
  max_len=16384
  [[ $target == mesh* ]] && max_len=65536
  status=0
  # CI: a fixed seed, so that a run repeats the same mutations from the same corpus.
  seed=()
  [[ $ci == 1 ]] && seed=(-seed=1)
  "$executable" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
    -print_final_stats=1 -artifact_prefix="$findings/" "${seed[@]}" \
    "$corpus" "$root/tests/fuzz/corpus/$target" > "$log" 2>&1 || status=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  size=$(find "$corpus" -type f | wc -l)
  result="ok"
  if [[ $status -ne 0 ]]; then
    # Replay the input that did it, alone, in fresh processes: a finding that reproduces fails the
    # run; one that does not (state left by earlier inputs inside a library) is reported with its
    # sanitizer summary and kept, but cannot become a regression test.
    artifact=$(ls -t "$findings"/* 2>/dev/null | head -1 || true)
    reproduced=0
    if [[ -n "$artifact" ]]; then
      for attempt in 1 2 3; do
        "$executable" -timeout=10 -rss_limit_mb=2048 "$artifact" > "$log.replay" 2>&1 ||
          { reproduced=1; break; }
      done
    else
      reproduced=1  # nothing to replay: count it
    fi
    if [[ $reproduced == 1 ]]; then
      result="FINDING (see $log and $findings)"
      failed=1
    else
      result="NOT REPRODUCED alone (kept: $artifact)"
    fi
  fi
  printf '%-16s %12s %10s %8s %s\n' "$target" "${executions:-?}" "${rate:-?}" "$size" "$result"
  if [[ $status -ne 0 ]]; then
    grep -E "ERROR: |SUMMARY: |^ *#[0-9]+ 0x" "$log" | head -30 | sed 's/^/    /' || true
  fi
  if [[ $merge == 1 && $status -eq 0 ]]; then
    "$executable" -merge=1 -max_len="$max_len" "$root/tests/fuzz/corpus/$target" "$corpus" \
      >> "$log" 2>&1
  fi
done
exit $failed
