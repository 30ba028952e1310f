# shellcheck shell=bash
# Sourced by bench/gpu/run.sh and bench/gpu/scaling.sh: the MPI build of scree-solver and
# gpu_rank_tests (xz-packed in a carry folder, plain in a prepare.sh folder) into <work>/mpi, and
# the Open MPI of <build>/mpi/mpi.tar.xz installed and put on the PATH (mpi_unpack.sh).
# Usage: source bench/gpu/mpi_tools.sh; prepare_mpi_tools <build folder> <work folder>
# Sets MPI_SOLVER and MPI_RANK_TESTS; returns non-zero (after a message) when it cannot.
prepare_mpi_tools() {
  local build=$1 work=$2 file name
  if [ ! -e "$build/mpi/mpi.tar.xz" ]; then
    echo "no $build/mpi/mpi.tar.xz: build the folder with bench/gpu/prepare.sh (it packs Open MPI)"
    return 1
  fi
  mkdir -p "$work/mpi"
  for file in mpi/scree-solver tests/gpu/gpu_rank_tests; do
    name=$(basename "$file")
    if [ -e "$build/mpi/$name.xz" ]; then
      xz -dc "$build/mpi/$name.xz" > "$work/mpi/$name" || return 1
    elif [ -e "$build/$file" ]; then
      cp "$build/$file" "$work/mpi/$name" || return 1
    fi
    [ -e "$work/mpi/$name" ] && chmod +x "$work/mpi/$name"
  done
  bash bench/gpu/mpi_unpack.sh "$build/mpi/mpi.tar.xz" "$work/mpi/open-mpi" || return 1
  # shellcheck source=/dev/null
  source "$work/mpi/open-mpi/mpi.env"
  export MPI_SOLVER="$work/mpi/scree-solver"
  export MPI_RANK_TESTS="$work/mpi/gpu_rank_tests"
}
