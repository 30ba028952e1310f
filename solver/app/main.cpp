// scree-solver: runs a case directory written by scree-gencase (under mpirun: one part of the
// domain per rank, docs/distributed.md).
#include <iostream>

#include "solver/app/run_options.hpp"
#include "solver/app/simulation_run.hpp"
#include "solver/distributed/process_ranks.hpp"

int main(int argc, char** argv) {
  scree::RunOptions options;
  try {
    options = scree::parse_run_options(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << error.what();
    return 1;
  }
  std::unique_ptr<scree::distributed::ProcessRanks> ranks;
  try {
    ranks = std::make_unique<scree::distributed::ProcessRanks>(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "scree-solver: error: " << error.what() << "\n";
    return 1;
  }
  options.ranks = ranks.get();
  try {
    const scree::RunResult result = scree::run_simulation(options, std::cerr);
    return result.exit_code;
  } catch (const std::exception& error) {
    std::cerr << "scree-solver: error";
    if (ranks->rank_count() > 1) std::cerr << " on rank " << ranks->rank();
    std::cerr << ": " << error.what() << "\n";
    // The other ranks would wait for this one in their next exchange.
    if (ranks->rank_count() > 1) ranks->abort_all(1);
    return 1;
  }
}
