#!/usr/bin/env bash
# Decompresses, in place, the binaries bench/gpu/carry.sh packed with xz (the carry limit is
# 64 MiB; CUDA binaries shrink about 5x): every *.xz under <folder>/solver, tests and validation.
# run.sh and suite.sh call it first; a folder with nothing packed is left as it is.
# Usage: bench/gpu/unpack_carry.sh <folder>
set -euo pipefail
folder=${1:?usage: unpack_carry.sh <folder>}
for sub in solver tests validation; do
  [ -d "$folder/$sub" ] || continue
  find "$folder/$sub" -name "*.xz" -print0 | while IFS= read -r -d '' packed; do
    xz -d -f "$packed"
    chmod +x "${packed%.xz}"
  done
done
