#include "solver/distributed/process_ranks.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#if defined(SCREE_HAVE_MPI)
#include <mpi.h>

#include "solver/distributed/mpi_rank_exchange.hpp"
#endif

namespace scree::distributed {

int launcher_rank_count() {
  // Open MPI's mpirun, then the PMI variables of MPICH's Hydra and of Slurm.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_NTASKS"}) {
    if (const char* value = std::getenv(name)) {
      const int count = std::atoi(value);
      if (count > 0) return count;
    }
  }
  return 1;
}

ProcessRanks::ProcessRanks(int& argc, char**& argv) {
  const int launched = launcher_rank_count();
#if defined(SCREE_HAVE_MPI)
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK")) {
    // Only the main thread calls MPI (the OpenMP threads never do).
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    initialized_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &rank_count_);
  }
#else
  (void)argc;
  (void)argv;
  if (launched > 1) {
    throw std::runtime_error(
        "launched as " + std::to_string(launched) +
        " ranks, but this scree-solver was built without MPI: install libopenmpi-dev and "
        "rebuild (cmake finds MPI), or run one process");
  }
#endif
  (void)launched;
}

ProcessRanks::~ProcessRanks() {
#if defined(SCREE_HAVE_MPI)
  if (initialized_) MPI_Finalize();
#endif
}

std::unique_ptr<RankExchange> ProcessRanks::make_exchange(const CellGrid& grid,
                                                          double halo_width) const {
#if defined(SCREE_HAVE_MPI)
  if (rank_count_ > 1) return std::make_unique<MpiRankExchange>(MPI_COMM_WORLD, grid, halo_width);
#else
  (void)grid;
  (void)halo_width;
#endif
  return nullptr;
}

void ProcessRanks::sum(double* values, std::size_t count) const {
#if defined(SCREE_HAVE_MPI)
  if (!initialized_ || rank_count_ <= 1) return;
  // In pieces that an int counts (MPI's count argument).
  constexpr std::size_t kPiece = std::size_t{1} << 27;
  for (std::size_t begin = 0; begin < count; begin += kPiece) {
    const std::size_t piece = count - begin < kPiece ? count - begin : kPiece;
    MPI_Allreduce(MPI_IN_PLACE, values + begin, static_cast<int>(piece), MPI_DOUBLE, MPI_SUM,
                  MPI_COMM_WORLD);
  }
#else
  (void)values;
  (void)count;
#endif
}

void ProcessRanks::abort_all(int exit_code) const {
#if defined(SCREE_HAVE_MPI)
  if (initialized_ && rank_count_ > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
  std::exit(exit_code);
}

}  // namespace scree::distributed
