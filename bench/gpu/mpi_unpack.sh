#!/usr/bin/env bash
# Installs the Open MPI of bench/gpu/mpi_bundle.sh on a GPU machine without MPI (as root: Open
# MPI's folders go to their absolute paths, which such a machine does not have) and writes
# <folder>/mpi.env, to be sourced: PATH, LD_LIBRARY_PATH, shared-memory transport, no load
# warnings from the plugins left out, root allowed.
# Usage: bench/gpu/mpi_unpack.sh <mpi.tar.xz> <folder>
set -euo pipefail
archive=${1:?usage: mpi_unpack.sh <mpi.tar.xz> <folder>}
folder=${2:?usage: mpi_unpack.sh <mpi.tar.xz> <folder>}
mkdir -p "$folder"
folder=$(cd "$folder" && pwd)
tar -xJf "$archive" -C "$folder"
if [ -n "$(ls -A /usr/lib/x86_64-linux-gnu/openmpi/lib 2> /dev/null)" ] &&
  [ ! -e "$folder/.installed" ]; then
  echo "this machine has an Open MPI of its own in /usr/lib/x86_64-linux-gnu/openmpi: leaving it"
else
  cp -a "$folder/root/." /
  touch "$folder/.installed"
fi
cat > "$folder/mpi.env" <<ENV
export PATH=$folder/bin:\$PATH
export LD_LIBRARY_PATH=$folder/libraries\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}
export OMPI_MCA_btl=self,vader
export OMPI_MCA_pml=ob1
export OMPI_MCA_mca_base_component_show_load_errors=0
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export SCREE_MPIEXEC=$folder/bin/orterun
ENV
echo "Open MPI unpacked; source $folder/mpi.env"
