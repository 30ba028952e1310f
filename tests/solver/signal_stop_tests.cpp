// SIGINT/SIGTERM stop a run cleanly: the step finishes, a final frame is written, run.json says
// "interrupted", and --restart continues from there.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <thread>

#include "solver/app/state_frames.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/case_directory.hpp"
#include "test_particles.hpp"

namespace {

namespace fs = std::filesystem;

std::string make_long_case(const fs::path& folder) {
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.3, 0.005, true);
  parameters.time_out = 0.05;
  parameters.time_max = 1000.0;  // far longer than the test lets it run
  const scree::SolverSettings settings = scree::make_solver_settings(parameters);
  scree::io::CaseData data;
  data.parameters = parameters;
  data.particles =
      scree::frame_from_state(scree::testing::lattice_fluid(parameters, 0.2, 5), settings);
  fs::remove_all(folder);
  scree::io::write_case_directory((folder / "case").string(), data);
  return (folder / "case").string();
}

int run_and_signal(const std::string& case_directory, const fs::path& output, int signal_number,
                   bool restart = false) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    execl(SCREE_SOLVER_EXECUTABLE, SCREE_SOLVER_EXECUTABLE, case_directory.c_str(), output.c_str(),
          "--quiet", restart ? "--restart" : "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  // The handlers are installed before the first frame is written: wait for a frame, then a bit.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(output / "frames" / "frame_000000.bin") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(child, signal_number);
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("SIGTERM and SIGINT stop the solver cleanly with a final frame", "[signals]") {
  for (const int signal_number : {SIGTERM, SIGINT}) {
    const fs::path folder =
        fs::temp_directory_path() / ("scree_signal_" + std::to_string(signal_number));
    const std::string case_directory = make_long_case(folder);
    const fs::path output = folder / "out";
    INFO("signal " << signal_number);
    REQUIRE(run_and_signal(case_directory, output, signal_number) == 3);
    const std::string summary = scree::io::read_whole_file((output / "run.json").string());
    REQUIRE_THAT(summary,
                 Catch::Contains("\"status\": \"interrupted\"") && Catch::Contains("--restart"));
    std::uint64_t frames = 0, last_step = 0;
    for (const auto& entry : fs::directory_iterator(output / "frames")) {
      const scree::io::Frame frame = scree::io::read_frame(entry.path().string());
      last_step = std::max<std::uint64_t>(last_step, frame.step);
      ++frames;
    }
    REQUIRE(frames >= 2);    // the initial frame and the final one
    REQUIRE(last_step > 0);  // the final frame holds the state reached
    // --restart continues from the final frame.
    REQUIRE(run_and_signal(case_directory, output, SIGTERM, true) == 3);
    REQUIRE_THAT(scree::io::read_whole_file((output / "run.json").string()),
                 Catch::Contains("\"restarted_from_frame\": ") &&
                     !Catch::Contains("\"restarted_from_frame\": -1"));
  }
}
