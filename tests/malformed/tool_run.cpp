#include "tool_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

namespace scree::testing {

ToolRun run_tool(const std::string& executable, const std::vector<std::string>& arguments,
                 double time_limit_seconds) {
  char output_path[] = "/tmp/scree_tool_output_XXXXXX";
  const int output_descriptor = mkstemp(output_path);
  if (output_descriptor < 0) throw std::runtime_error("mkstemp failed");
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(executable.c_str()));
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    dup2(output_descriptor, STDOUT_FILENO);
    dup2(output_descriptor, STDERR_FILENO);
    execv(executable.c_str(), argv.data());
    _exit(127);
  }
  close(output_descriptor);
  ToolRun run;
  int status = 0;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(time_limit_seconds);
  while (true) {
    const pid_t ended = waitpid(child, &status, WNOHANG);
    if (ended == child) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      run.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!run.timed_out && WIFEXITED(status)) {
    run.exited = true;
    run.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    run.signal_number = WTERMSIG(status);
  }
  std::ifstream in(output_path, std::ios::binary);
  run.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::remove(output_path);
  return run;
}

}  // namespace scree::testing
