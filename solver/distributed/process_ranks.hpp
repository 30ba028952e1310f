// The ranks of one scree-solver launch (docs/distributed.md). A process started by an MPI
// launcher (mpirun, srun) joins MPI_COMM_WORLD; any other process is one rank alone and never
// touches MPI. A scree-solver built without MPI refuses a launch of several ranks instead of
// running the case several times into one folder.
#pragma once

#include <cstddef>
#include <memory>

#include "solver/backend/rank_exchange.hpp"
#include "solver/neighbors/cell_grid.hpp"

namespace scree::distributed {

class ProcessRanks {
 public:
  // MPI_Init_thread when launched by an MPI launcher; throws std::runtime_error when several
  // ranks were launched and this build has no MPI.
  ProcessRanks(int& argc, char**& argv);
  ~ProcessRanks();
  ProcessRanks(const ProcessRanks&) = delete;
  ProcessRanks& operator=(const ProcessRanks&) = delete;

  int rank() const { return rank_; }
  int rank_count() const { return rank_count_; }
  // The exchange of a run over all ranks (null on one rank).
  std::unique_ptr<RankExchange> make_exchange(const CellGrid& grid, double halo_width) const;
  // Sums `values` over all ranks, in place (MPI_Allreduce; nothing on one rank): for the work
  // before the run's exchange exists (reading the case in shares).
  void sum(double* values, std::size_t count) const;
  // Ends every rank (after an error on one, the others would wait for it forever).
  [[noreturn]] void abort_all(int exit_code) const;

 private:
  int rank_ = 0;
  int rank_count_ = 1;
  bool initialized_ = false;
};

// The rank count an MPI launcher announced in the environment (1 without a launcher).
int launcher_rank_count();

}  // namespace scree::distributed
