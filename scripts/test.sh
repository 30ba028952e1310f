#!/usr/bin/env bash
# Sets everything up and runs the tests: install dependencies, build (Release, ccache), then ctest
# for the unit, parity and validation labels. GPU tests skip cleanly without a GPU.
# Usage: scripts/test.sh [ctest arguments...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SCREE_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
export CCACHE_DIR="${CCACHE_DIR:-$root/.cache/ccache}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"
cd "$build"
ctest --output-on-failure -L "unit|parity|validation" "$@"
