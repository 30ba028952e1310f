#!/usr/bin/env bash
# Benchmark: place about 10,000 rocks of a debris field (issue 5) with scree-gencase and print
# the wall seconds and peak memory (GNU time -v), the rock count and the placement's own timing.
#   bash bench/debris/place_10000.sh [BUILD_DIR]      (default: build)
# Record the numbers with date and machine in docs/benchmarks.md ("Debris placement").
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
gencase="$build/gencase/scree-gencase"
[[ -x "$gencase" ]] || { echo "no $gencase; build the scree-gencase target first" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "needs GNU time (/usr/bin/time; Debian package time)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
/usr/bin/time -v "$gencase" "$root/bench/debris/place_10000.xml" "$work/case" --no-preview \
  > "$work/summary.txt" 2> "$work/time.txt" || { cat "$work/time.txt" >&2; exit 1; }
rocks=$(($(wc -l < "$work/case/debris_debris_rocks.csv") - 2))
seconds=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/time.txt")
memory=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")
user=$(sed -n 's/.*User time (seconds): //p' "$work/time.txt")
system=$(sed -n 's/.*System time (seconds): //p' "$work/time.txt")
echo "machine: $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
echo "date:    $(date -u +%Y-%m-%dT%H:%MZ)   commit $(git -C "$root" rev-parse --short HEAD)"
echo "rocks:   $rocks placed"
echo "gencase: wall $seconds (m:ss), CPU ${user} s user + ${system} s system, peak memory $((memory / 1024)) MiB"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min; other jobs inflate wall time)"
grep -E "debris '|mass  |placement|deviation|particles  " "$work/summary.txt" || true
grep -E "warning" "$work/time.txt" || true
