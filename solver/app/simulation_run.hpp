// The time loop of scree-solver: load the case (or the last complete frame on --restart), step
// the backend, write frames every TimeOut, stop cleanly on instability or SIGINT/SIGTERM, and
// write run.json.
#pragma once

#include <iosfwd>
#include <string>

#include "solver/app/run_options.hpp"

namespace scree {

struct RunResult {
  int exit_code = 0;   // 0 finished, 1 bad input, 2 unstable, 3 interrupted
  std::string status;  // finished | unstable | interrupted | failed
  std::string message;
};

RunResult run_simulation(const RunOptions& options, std::ostream& log);

}  // namespace scree
