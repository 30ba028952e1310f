// Runs a tool of the pipeline as a child process with a time limit, capturing what it prints.
#pragma once

#include <string>
#include <vector>

namespace scree::testing {

struct ToolRun {
  bool exited = false;     // ended by exit (not by a signal, not killed at the time limit)
  int exit_code = -1;      // when exited
  int signal_number = 0;   // when ended by a signal
  bool timed_out = false;  // killed at the time limit
  std::string output;      // stdout and stderr together
};

// Runs `executable` with `arguments`; kills it (SIGKILL) after `time_limit_seconds`.
ToolRun run_tool(const std::string& executable, const std::vector<std::string>& arguments,
                 double time_limit_seconds);

}  // namespace scree::testing
