#!/usr/bin/env bash
# Packs this machine's Open MPI (Debian's openmpi-bin and libopenmpi3, with PMIx) for a GPU
# machine that has no MPI, so that GPU ranks can be launched there (docs/distributed.md):
#   <out>/mpi.tar.xz   root/      Open MPI's own folders at their absolute paths (plugins, help
#                                 texts, configuration)
#                      bin/       orterun (mpirun)
#                      libraries/ the shared libraries they need beyond glibc (LD_LIBRARY_PATH)
# Plugins that need more (InfiniBand, UCX, libfabric, ...) are left out: on one host ranks talk
# through shared memory (btl vader). bench/gpu/mpi_unpack.sh installs it on the GPU machine.
# Usage: bench/gpu/mpi_bundle.sh <out folder>
set -euo pipefail
out=${1:?usage: mpi_bundle.sh <out folder>}
command -v orterun > /dev/null || { echo "needs openmpi-bin (bash scripts/install-deps.sh)"; exit 1; }
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
multiarch=/usr/lib/x86_64-linux-gnu
mkdir -p "$stage/bin" "$stage/root$multiarch" "$stage/root/usr/share" \
  "$stage/root/etc" "$stage/libraries"
cp -a "$multiarch/openmpi" "$stage/root$multiarch/"
rm -rf "$stage/root$multiarch/openmpi/include" "$stage/root$multiarch/openmpi/lib/"*.a
mkdir -p "$stage/root$multiarch/pmix2"
cp -a "$multiarch/pmix2/lib" "$stage/root$multiarch/pmix2/"
[ -d "$multiarch/pmix2/share" ] && cp -a "$multiarch/pmix2/share" "$stage/root$multiarch/pmix2/"
rm -f "$stage/root$multiarch/pmix2/lib/"*.a
cp -a /usr/share/openmpi "$stage/root/usr/share/"
cp -a /etc/openmpi "$stage/root/etc/"
cp /usr/bin/orterun "$stage/bin/orterun"

# glibc and the compiler's runtime are on every machine that runs our binaries.
is_base() {
  case "$1" in
    linux-vdso.so.* | ld-linux-* | libc.so.* | libm.so.* | libdl.so.* | libpthread.so.* | \
      librt.so.* | libstdc++.so.* | libgcc_s.so.*) return 0 ;;
  esac
  return 1
}
# The core: orterun, the MPI libraries and PMIx.
core=(/usr/bin/orterun "$multiarch/libmpi.so.40" "$multiarch/libmpi_cxx.so.40"
  "$multiarch/pmix2/lib/libpmix.so.2")
for binary in "${core[@]}"; do
  while read -r name path; do
    is_base "$name" && continue
    [ -n "$path" ] && [ -e "$path" ] && cp -Ln "$path" "$stage/libraries/$name"
  done < <(ldd "$binary" | awk '$2 == "=>" { print $1, $3 }')
done
cp -Ln "$multiarch/libmpi.so.40" "$multiarch/libmpi_cxx.so.40" "$stage/libraries/"
# A plugin stays only when every library it needs is in the bundle or in glibc.
kept=0 dropped=0
while IFS= read -r -d '' plugin; do
  needs_more=0
  while read -r name; do
    is_base "$name" && continue
    [ -e "$stage/libraries/$name" ] && continue
    case "$name" in libmpi*.so.* | libopen-*.so.* | libmca_common_*.so.* | libpmix.so.*) continue ;; esac
    needs_more=1
  done < <(objdump -p "$plugin" | awk '$1 == "NEEDED" { print $2 }')
  if [ "$needs_more" = 1 ]; then
    rm -f "$plugin"
    dropped=$((dropped + 1))
  else
    kept=$((kept + 1))
  fi
done < <(find "$stage/root$multiarch/openmpi/lib/openmpi3" "$stage/root$multiarch/pmix2/lib/pmix" \
  -name "*.so" -print0)
mkdir -p "$out"
tar -cJf "$out/mpi.tar.xz" -C "$stage" root bin libraries
echo "$out/mpi.tar.xz: $(du -b "$out/mpi.tar.xz" | cut -f1) bytes; plugins kept $kept, left out $dropped"
