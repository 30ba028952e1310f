// The disk space check of scree-solver (solver/app/disk_space_check.hpp): the numbers, and a run
// whose frames could never fit stopping before its first frame with needed and available.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/app/disk_space_check.hpp"
#include "solver/app/state_frames.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/io/case_directory.hpp"
#include "test_particles.hpp"

namespace {

namespace fs = std::filesystem;

}  // namespace

TEST_CASE("The frame size estimate matches the encoded frame", "[disk]") {
  const scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.05, 0.005, true);
  scree::io::Frame frame = scree::frame_from_state(
      scree::testing::lattice_fluid(parameters, 0.1, 3), scree::make_solver_settings(parameters));
  frame.metadata["lost_total"] = "0";
  frame.metadata["dt_sum"] = "0.125";
  CHECK(scree::encoded_frame_bytes(frame) == scree::io::encode_frame(frame).size());
}

TEST_CASE("Frames to write count the final and, on a fresh run, the initial frame", "[disk]") {
  CHECK(scree::frames_to_write(0.0, 1.0, 0.1, true) == 12);
  CHECK(scree::frames_to_write(0.5, 1.0, 0.1, false) == 6);
  CHECK(scree::frames_to_write(1.0, 1.0, 0.1, false) == 1);
}

TEST_CASE("Too little disk space is refused with needed and available", "[disk]") {
  CHECK_NOTHROW(scree::require_disk_space("out", 1000, 10, std::uint64_t{1} << 30));
  REQUIRE_THROWS_WITH(scree::require_disk_space("out", 2'000'000, 1000, 1'000'000'000),
                      Catch::Contains("not enough disk space in 'out'") &&
                          Catch::Contains("1000 frames of 2.0 MB need 2.0 GB") &&
                          Catch::Contains("but 1.0 GB are available") &&
                          Catch::Contains("raise TimeOut"));
  // No wrap-around for absurd sizes.
  CHECK_THROWS(scree::require_disk_space("out", std::uint64_t{1} << 62, 1 << 20, 1000));
  CHECK(scree::available_disk_bytes(fs::temp_directory_path().string()) > 0);
  CHECK_THROWS_WITH(scree::available_disk_bytes("/no/such/folder"),
                    Catch::Contains("/no/such/folder"));
}

TEST_CASE("scree-solver stops before the first frame when the frames cannot fit on the disk",
          "[disk]") {
  const fs::path folder = fs::temp_directory_path() / "scree_disk_space";
  fs::remove_all(folder);
  // 40,000 particles (about 1.7 MB a frame) and 1e7 frames: far beyond any disk.
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.001, true);
  parameters.time_max = 1.0;
  parameters.time_out = 1e-7;
  scree::io::CaseData data;
  data.parameters = parameters;
  data.particles = scree::frame_from_state(scree::testing::lattice_fluid(parameters, 0.1, 5),
                                           scree::make_solver_settings(parameters));
  scree::io::write_case_directory((folder / "case").string(), data);
  const double needed = 1.0e7 * 1.6e6;
  REQUIRE(needed > 10.0 * static_cast<double>(
                              scree::available_disk_bytes(fs::temp_directory_path().string())));

  const fs::path log = folder / "solver.log";
  const std::string command = std::string(SCREE_SOLVER_EXECUTABLE) + " " +
                              (folder / "case").string() + " " + (folder / "out").string() +
                              " --threads 1 --quiet > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  INFO(text.str());
  CHECK_THAT(text.str(),
             Catch::Contains("not enough disk space in '" + (folder / "out").string()) &&
                 Catch::Contains("10000002 frames") && Catch::Contains("are available"));
  // Nothing was written: no frame, so nothing half-done.
  std::size_t frames = 0;
  if (fs::is_directory(folder / "out" / "frames"))
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder / "out" / "frames"))
      ++frames;
  CHECK(frames == 0);
  fs::remove_all(folder);
}
