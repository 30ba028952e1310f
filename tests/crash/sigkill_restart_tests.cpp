// Crash safety: scree-solver is killed with SIGKILL at 24 random moments of one run (frames are
// written every few steps, so some kills land while a frame is being written). After every kill
// each frame on disk must read with a good CRC, and --restart must carry the run on; the final
// frame must be bit-identical to that of an uninterrupted run (CPU backend, one thread).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include "solver/app/state_frames.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/io/case_directory.hpp"
#include "test_particles.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kKillCount = 24;

std::string make_case(const fs::path& folder) {
  // 2D periodic box of 1,600 particles with a velocity perturbation.
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.005, true);
  parameters.time_max = 0.06;
  parameters.time_out = 1e-4;  // about one frame per step: many kills land in a write
  const scree::SolverSettings settings = scree::make_solver_settings(parameters);
  scree::io::CaseData data;
  data.parameters = parameters;
  data.particles =
      scree::frame_from_state(scree::testing::lattice_fluid(parameters, 0.3, 11), settings);
  scree::io::write_case_directory((folder / "case").string(), data);
  return (folder / "case").string();
}

pid_t start_solver(const std::string& case_directory, const fs::path& output, bool restart) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    setenv("OMP_NUM_THREADS", "1", 1);
    execl(SCREE_SOLVER_EXECUTABLE, SCREE_SOLVER_EXECUTABLE, case_directory.c_str(), output.c_str(),
          "--backend", "cpu", "--threads", "1", "--quiet", restart ? "--restart" : "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return child;
}

// Waits for the child; returns its exit code, or -signal when a signal ended it.
int wait_for(pid_t child) {
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::vector<fs::path> frame_files(const fs::path& output) {
  std::vector<fs::path> frames;
  if (!fs::is_directory(output / "frames")) return frames;
  for (const auto& entry : fs::directory_iterator(output / "frames"))
    if (entry.path().extension() == ".bin") frames.push_back(entry.path());
  std::sort(frames.begin(), frames.end());
  return frames;
}

std::size_t temporary_files(const fs::path& output) {
  std::size_t count = 0;
  if (!fs::is_directory(output / "frames")) return count;
  for (const auto& entry : fs::directory_iterator(output / "frames"))
    if (entry.path().extension() == ".tmp") ++count;
  return count;
}

}  // namespace

TEST_CASE("SIGKILL at random moments loses nothing and --restart ends bit-identical", "[crash]") {
  const fs::path folder = fs::temp_directory_path() / "scree_sigkill_restart";
  fs::remove_all(folder);
  const std::string case_directory = make_case(folder);

  // The uninterrupted run, timed so that the kills spread over it.
  const fs::path reference = folder / "reference";
  const auto start = std::chrono::steady_clock::now();
  REQUIRE(wait_for(start_solver(case_directory, reference, false)) == 0);
  const double run_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<fs::path> reference_frames = frame_files(reference);
  REQUIRE(reference_frames.size() >= 40);
  const scree::io::Frame expected = scree::io::read_frame(reference_frames.back().string());

  const fs::path output = folder / "killed";
  std::uint64_t random_state = 2026;
  int kills = 0, kills_leaving_temporary = 0, restarts = 0;
  for (int attempt = 0; kills < kKillCount && attempt < 4 * kKillCount; ++attempt) {
    const bool restart = !frame_files(output).empty();
    const pid_t child = start_solver(case_directory, output, restart);
    restarts += restart ? 1 : 0;
    // Uniform in [0, 1.2 T / kills] for a run of T seconds: the kills spread over about 60 % of
    // the run (the rest is start-up), so every life makes a little progress and dies.
    const double delay =
        1.2 * run_seconds / kKillCount * scree::testing::uniform_number(random_state);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(child, SIGKILL);
    const int status = wait_for(child);
    if (status == 0) break;  // the run reached its end before the kill
    REQUIRE(status == -SIGKILL);
    ++kills;
    if (temporary_files(output) > 0) ++kills_leaving_temporary;
    // Every frame on disk is complete: magic, end marker, CRC, sizes.
    for (const fs::path& frame : frame_files(output)) {
      INFO("after kill " << kills << ": " << frame.string());
      CHECK_NOTHROW(scree::io::read_frame(frame.string()));
    }
  }
  INFO(kills << " kills (" << kills_leaving_temporary << " during a frame write), " << restarts
             << " restarts, a run takes " << run_seconds << " s");
  REQUIRE(kills >= 20);

  // Run to the end and compare with the uninterrupted run, bit for bit.
  REQUIRE(wait_for(start_solver(case_directory, output, !frame_files(output).empty())) == 0);
  const std::vector<fs::path> frames = frame_files(output);
  REQUIRE(frames.back().filename() == reference_frames.back().filename());
  const scree::io::Frame actual = scree::io::read_frame(frames.back().string());
  CHECK(actual.step == expected.step);
  CHECK(actual.time == expected.time);
  CHECK(actual.particle_count == expected.particle_count);
  CHECK(scree::io::encode_frame(actual) == scree::io::encode_frame(expected));
  // Every frame both runs wrote matches too.
  for (const fs::path& frame : frames) {
    INFO(frame.filename().string());
    CHECK(scree::io::encode_frame(scree::io::read_frame(frame.string())) ==
          scree::io::encode_frame(
              scree::io::read_frame((reference / "frames" / frame.filename()).string())));
  }
  fs::remove_all(folder);
}
