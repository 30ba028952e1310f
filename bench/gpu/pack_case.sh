#!/usr/bin/env bash
# Packs a case folder made here (e.g. with debris, which needs the geometry build) small enough to
# carry to the GPU machine: what the solver reads (parameters.txt, particles.bin, bodies.txt,
# materials.txt), particles.bin and bodies.txt compressed with xz (a 13.5 M-particle case with
# 10,048 rocks: 650 MB -> 8 MB, the lattice compresses well). bench/gpu/bodies.sh unpacks it with Python's lzma module.
# Usage: bench/gpu/pack_case.sh <case folder> <packed folder>
set -euo pipefail
source=${1:?case folder}
packed=${2:?packed folder}
mkdir -p "$packed"
for file in parameters.txt materials.txt; do
  [ -f "$source/$file" ] && cp "$source/$file" "$packed/"
done
for file in particles.bin bodies.txt; do
  [ -f "$source/$file" ] || continue
  xz -T"$(nproc)" -6 -c "$source/$file" > "$packed/$file.xz.tmp"
  mv "$packed/$file.xz.tmp" "$packed/$file.xz"
done
du -sh "$packed"
