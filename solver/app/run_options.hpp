// Command-line options of scree-solver.
#pragma once

#include <cstdint>
#include <string>

namespace scree {

namespace distributed {
class ProcessRanks;  // solver/distributed/process_ranks.hpp
}

struct RunOptions {
  std::string case_directory;
  std::string output_directory;
  std::string backend = "cpu";  // cpu | gpu
  int threads = 0;              // 0: OpenMP default
  bool restart = false;
  double time_max = -1.0;       // overrides TimeMax when > 0
  std::uint64_t max_steps = 0;  // stop after this many steps (0: no limit)
  bool quiet = false;
  double progress_interval_seconds = 2.0;
  // The ranks of an MPI launch (null or one rank: the run is this process's alone).
  const distributed::ProcessRanks* ranks = nullptr;
};

// Parses argv; throws std::invalid_argument with usage text on bad input.
RunOptions parse_run_options(int argc, char** argv);
std::string run_usage();

}  // namespace scree
