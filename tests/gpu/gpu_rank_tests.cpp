// The CUDA backend on several ranks (rank_staging.cuh): the 3D dam break on one GPU rank and,
// through an MPI launcher, on two and three GPU ranks (sharing the GPUs there are) gives the
// same particles, mass and momentum, and the same positions to round-off; a restart from 2-rank
// frames on 3 ranks continues alike. Likewise the dam break with three moving cubes across the
// cuts of tests/distributed/dambreak_bodies.xml (body loads summed over the ranks, springs
// handed over with the body particles that change rank).
// Needs a GPU, an MPI launcher ($SCREE_MPIEXEC, else mpiexec on the PATH) and a scree-solver
// built with MPI ($SCREE_GPU_RANK_SOLVER, else this build's); the cases come from
// $SCREE_GPU_CASES/dambreak3d and $SCREE_GPU_CASES/dambreak_bodies (bench/gpu/run.sh makes them,
// the first at dp 0.02).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "gpu_test_support.hpp"
#include "solver/app/state_frames.hpp"
#include "solver/io/case_directory.hpp"
#include "solver/io/frame.hpp"
#include "solver/physics/particle_kind.hpp"
#include "tests/distributed/body_pose_rows.hpp"
#include "tests/distributed/traffic_line.hpp"

namespace fs = std::filesystem;
using scree::gpu_testing::skip_without_gpu;

namespace {

std::string environment(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

std::string launcher() {
  const std::string named = environment("SCREE_MPIEXEC", "");
  if (!named.empty()) return named;
  return std::system("command -v mpiexec > /dev/null 2>&1") == 0 ? "mpiexec" : "";
}

// True (after a "skipped" line) when this machine cannot run GPU ranks.
bool skip_without_ranks(const std::string& test_name) {
  if (skip_without_gpu(test_name)) return true;
  if (launcher().empty()) {
    std::cout << test_name << ": skipped: no MPI launcher (set SCREE_MPIEXEC)" << std::endl;
    return true;
  }
  return false;
}

const fs::path& work_folder() {
  static const fs::path folder = [] {
    const fs::path path = fs::temp_directory_path() / "scree_gpu_rank_tests";
    fs::remove_all(path);
    fs::create_directories(path);
    return path;
  }();
  return folder;
}

fs::path case_folder(const std::string& name = "dambreak3d") {
  const std::string cases = environment("SCREE_GPU_CASES", "");
  if (cases.empty())
    FAIL("set SCREE_GPU_CASES to a folder holding " + name + " (bench/gpu/run.sh)");
  const fs::path folder = fs::path(cases) / name;
  if (!fs::exists(folder / "parameters.txt")) FAIL(folder.string() + " holds no case");
  return folder;
}

int run(int ranks, const fs::path& output, const std::string& extra,
        const fs::path& case_directory) {
  // A run that hangs (ranks waiting on each other) fails after 2 minutes instead of holding the
  // device call.
  std::string command = "timeout --kill-after=10 120 ";
  if (ranks > 1) {
    command += "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + launcher() +
               " --oversubscribe -np " + std::to_string(ranks) + " ";
  }
  command += environment("SCREE_GPU_RANK_SOLVER", SCREE_SOLVER_EXECUTABLE) + " " +
             case_directory.string() + " " + output.string() + " --backend gpu --quiet " + extra +
             " 2> " + output.string() + ".log";
  INFO(command);
  return std::system(command.c_str());
}

// `steps` steps on 2 ranks, then `steps` more on 3 from the last frame (restart on another rank
// count).
void run_restarted(const fs::path& output, int steps, const fs::path& case_directory) {
  const std::string count = std::to_string(steps);
  REQUIRE(run(2, output, "--max-steps " + count, case_directory) == 0);
  REQUIRE(run(3, output, "--restart --max-steps " + count, case_directory) == 0);
}

std::string log_of(const fs::path& output) {
  std::ifstream file(output.string() + ".log");
  return std::string((std::istreambuf_iterator<char>(file)), {});
}

scree::ParticleState last_frame(const fs::path& output, std::uint64_t& step) {
  fs::path last;
  for (const auto& entry : fs::directory_iterator(output / "frames")) {
    if (entry.path().extension() != ".bin") continue;  // not the folders of frame parts
    if (entry.path().filename().string() > last.filename().string()) last = entry.path();
  }
  const scree::io::Frame frame = scree::io::read_frame(last.string());
  step = frame.step;
  return scree::state_from_frame(frame);
}

void check_same_run(const scree::ParticleState& one, const scree::ParticleState& many, double dp) {
  const auto difference = scree::gpu_testing::compare_states(one, many);
  UNSCOPED_INFO("largest position difference " << difference.maximum_position << " m, density "
                                               << difference.maximum_density);
  CHECK(difference.missing == 0);
  CHECK(many.size() == one.size());
  // Summation order differs with the particle order in each cell: as the CPU/GPU parity bound.
  CHECK(difference.maximum_position < 1e-3 * dp);
  CHECK(difference.maximum_density < 1e-4);
  double momentum_one[3] = {0, 0, 0}, momentum_many[3] = {0, 0, 0};
  std::size_t fluid_one = 0, fluid_many = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    if (!scree::is_fluid(one.kind[i])) continue;
    ++fluid_one;
    momentum_one[0] += one.velocity[i].x, momentum_one[1] += one.velocity[i].y;
    momentum_one[2] += one.velocity[i].z;
  }
  for (std::size_t i = 0; i < many.size(); ++i) {
    if (!scree::is_fluid(many.kind[i])) continue;
    ++fluid_many;
    momentum_many[0] += many.velocity[i].x, momentum_many[1] += many.velocity[i].y;
    momentum_many[2] += many.velocity[i].z;
  }
  CHECK(fluid_many == fluid_one);
  for (int axis = 0; axis < 3; ++axis)
    CHECK(momentum_many[axis] == Approx(momentum_one[axis]).margin(1e-3));
}

}  // namespace

TEST_CASE("GPU ranks: a 3D dam break on 2 and 3 ranks gives one rank's result", "[gpu][ranks]") {
  if (skip_without_ranks("GPU ranks")) return;
  const fs::path case_directory = case_folder();
  const double dp = scree::io::read_case_directory(case_directory.string()).parameters.dp;
  // 100 steps: five rebalancing exchanges (every particle through the host), the rest with only
  // the particles near the cuts, overlapped with the half-step pass of the particles further in
  // (symplectic, no moving bodies).
  const std::string steps = "--max-steps 100";
  REQUIRE(run(1, work_folder() / "ranks1", steps, case_directory) == 0);
  std::uint64_t step_one = 0;
  const scree::ParticleState one = last_frame(work_folder() / "ranks1", step_one);
  for (int ranks : {2, 3}) {
    INFO(ranks << " ranks");
    const fs::path output = work_folder() / ("ranks" + std::to_string(ranks));
    REQUIRE(run(ranks, output, steps, case_directory) == 0);
    const std::string log = log_of(output);
    UNSCOPED_INFO(log);
    // Every exchange but the first and those that may cut again (one in 20).
    CHECK(scree::testing::overlapped_exchanges(log) > 90);
    std::uint64_t step = 0;
    const scree::ParticleState many = last_frame(output, step);
    CHECK(step == step_one);
    check_same_run(one, many, dp);
  }
  // Restart on another rank count: 50 steps on 2 ranks, the next 50 on 3.
  const fs::path restarted = work_folder() / "ranks2then3";
  run_restarted(restarted, 50, case_directory);
  std::uint64_t step = 0;
  const scree::ParticleState continued = last_frame(restarted, step);
  CHECK(step == step_one);
  check_same_run(one, continued, dp);
}

TEST_CASE("GPU ranks: a dam break with moving bodies across the cuts gives one rank's result",
          "[gpu][ranks]") {
  if (skip_without_ranks("GPU ranks with bodies")) return;
  const fs::path case_directory = case_folder("dambreak_bodies");
  const double dp = scree::io::read_case_directory(case_directory.string()).parameters.dp;
  // 800 steps (as rank_count_tests on CPU ranks): the water carries the pine cubes downstream, the
  // last across the second cut of 3 ranks, while the granite cube rests on wall particles of two
  // slabs.
  const std::string steps = "--max-steps 800";
  const fs::path single = work_folder() / "bodies1";
  REQUIRE(run(1, single, steps, case_directory) == 0);
  std::uint64_t step_one = 0;
  const scree::ParticleState one = last_frame(single, step_one);
  const auto poses_one = scree::testing::last_body_poses(single / "body_poses.csv");
  REQUIRE(poses_one.size() == 3);
  auto check_poses = [&](const fs::path& output) {
    const auto poses = scree::testing::last_body_poses(output / "body_poses.csv");
    REQUIRE(poses.size() == 3);
    for (std::size_t b = 0; b < 3; ++b) {
      for (int k = 0; k < 3; ++k) CHECK(poses[b][k] == Approx(poses_one[b][k]).margin(1e-3 * dp));
      for (int k = 3; k < 7; ++k) CHECK(poses[b][k] == Approx(poses_one[b][k]).margin(1e-4));
    }
  };
  for (int ranks : {2, 3}) {
    INFO(ranks << " ranks");
    const fs::path output = work_folder() / ("bodies" + std::to_string(ranks));
    REQUIRE(run(ranks, output, steps, case_directory) == 0);
    const std::string log = log_of(output);
    UNSCOPED_INFO(log);
    const int body_migrants = scree::testing::body_migrants(log);
    UNSCOPED_INFO("body particles that changed rank: " << body_migrants);
    if (ranks == 3) CHECK(body_migrants > 0);
    std::uint64_t step = 0;
    const scree::ParticleState many = last_frame(output, step);
    CHECK(step == step_one);
    check_same_run(one, many, dp);
    check_poses(output);
  }
  // Restart on another rank count (the springs gathered into the frame and handed out again).
  const fs::path restarted = work_folder() / "bodies2then3";
  run_restarted(restarted, 400, case_directory);
  std::uint64_t step = 0;
  const scree::ParticleState continued = last_frame(restarted, step);
  CHECK(step == step_one);
  check_same_run(one, continued, dp);
  check_poses(restarted);
}
