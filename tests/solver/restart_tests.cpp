// --restart continues from the last complete frame and reaches the same final state, bit for bit,
// as an uninterrupted run; an output folder with frames is never overwritten without --restart.
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>

#include "solver/app/simulation_run.hpp"
#include "solver/app/state_frames.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/io/case_directory.hpp"
#include "test_particles.hpp"

namespace {

namespace fs = std::filesystem;

std::string make_case(const fs::path& folder, const std::string& algorithm) {
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
  parameters.gravity = {0.0, 0.0, 0.0};
  parameters.step_algorithm = algorithm;
  parameters.time_out = 0.004;
  parameters.time_max = 0.02;
  const scree::SolverSettings settings = scree::make_solver_settings(parameters);
  scree::io::CaseData data;
  data.parameters = parameters;
  data.particles =
      scree::frame_from_state(scree::testing::lattice_fluid(parameters, 0.3, 3), settings);
  const std::string path = (folder / "case").string();
  scree::io::write_case_directory(path, data);
  return path;
}

scree::io::Frame last_frame(const fs::path& output) {
  fs::path newest;
  for (const auto& entry : fs::directory_iterator(output / "frames"))
    if (entry.path().extension() == ".bin" && entry.path() > newest) newest = entry.path();
  return scree::io::read_frame(newest.string());
}

scree::RunResult run(const std::string& case_directory, const fs::path& output, double time_max,
                     bool restart) {
  scree::RunOptions options;
  options.case_directory = case_directory;
  options.output_directory = output.string();
  options.time_max = time_max;
  options.restart = restart;
  options.quiet = true;
  std::ostringstream log;
  return scree::run_simulation(options, log);
}

}  // namespace

TEST_CASE("restart reproduces the uninterrupted run bit for bit", "[restart]") {
  for (const std::string algorithm : {"symplectic", "verlet"}) {
    const fs::path folder = fs::temp_directory_path() / ("scree_restart_" + algorithm);
    fs::remove_all(folder);
    const std::string case_directory = make_case(folder, algorithm);

    REQUIRE(run(case_directory, folder / "straight", 0.02, false).exit_code == 0);
    REQUIRE(run(case_directory, folder / "split", 0.0101, false).exit_code == 0);
    REQUIRE(run(case_directory, folder / "split", 0.02, true).exit_code == 0);

    const scree::io::Frame straight = last_frame(folder / "straight");
    const scree::io::Frame split = last_frame(folder / "split");
    INFO(algorithm);
    REQUIRE(straight.step == split.step);
    REQUIRE(straight.time == split.time);
    REQUIRE(straight.field("position").bytes == split.field("position").bytes);
    REQUIRE(straight.field("velocity").bytes == split.field("velocity").bytes);
    REQUIRE(straight.field("density").bytes == split.field("density").bytes);
    REQUIRE(straight.step > 20);
  }
}

TEST_CASE("an output folder with frames is not overwritten without --restart", "[restart]") {
  const fs::path folder = fs::temp_directory_path() / "scree_restart_guard";
  fs::remove_all(folder);
  const std::string case_directory = make_case(folder, "symplectic");
  REQUIRE(run(case_directory, folder / "out", 0.004, false).exit_code == 0);
  REQUIRE_THROWS_WITH(run(case_directory, folder / "out", 0.004, false),
                      Catch::Contains("already holds frames"));
}

TEST_CASE("restart skips a damaged last frame", "[restart]") {
  const fs::path folder = fs::temp_directory_path() / "scree_restart_damaged";
  fs::remove_all(folder);
  const std::string case_directory = make_case(folder, "symplectic");
  REQUIRE(run(case_directory, folder / "out", 0.012, false).exit_code == 0);
  const scree::io::Frame good = last_frame(folder / "out");
  // A later frame torn in half (as a crash of another writer could leave it).
  const fs::path torn =
      folder / "out" / "frames" / scree::io::frame_file_name(good.frame_index + 1);
  fs::copy_file(folder / "out" / "frames" / scree::io::frame_file_name(good.frame_index), torn);
  fs::resize_file(torn, fs::file_size(torn) / 2);
  REQUIRE(run(case_directory, folder / "out", 0.02, true).exit_code == 0);
  REQUIRE(last_frame(folder / "out").time >= 0.02 * (1 - 1e-9));
}

TEST_CASE("restart is exact while particles are being lost", "[restart]") {
  // A block of fluid falling out of the bottom of its domain: particles leave at many steps,
  // some of them right before a frame is written.
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.1, 0.01, false);
  parameters.gravity = {0.0, 0.0, -9.81};
  const scree::ParticleState particles = scree::testing::lattice_fluid(parameters, 0.05, 9);
  parameters.domain_min = {-0.05, 0.0, 0.02};  // the bottom rows start just inside the floor
  parameters.domain_max = {0.15, 0.0, 0.12};
  parameters.max_lost_fraction = 1.0;
  parameters.time_out = 0.004;
  const scree::SolverSettings settings = scree::make_solver_settings(parameters);
  scree::ParticleState inside;
  std::vector<std::uint8_t> outside(particles.size(), 0);
  for (std::size_t i = 0; i < particles.size(); ++i)
    outside[i] = particles.position[i].z < 0.02 ? 1 : 0;
  inside = scree::without_flagged(particles, outside);
  scree::io::CaseData data;
  data.parameters = parameters;
  data.parameters.fluid_count = inside.size();
  data.particles = scree::frame_from_state(inside, settings);
  const fs::path folder = fs::temp_directory_path() / "scree_restart_losing";
  fs::remove_all(folder);
  const std::string case_directory = (folder / "case").string();
  scree::io::write_case_directory(case_directory, data);

  REQUIRE(run(case_directory, folder / "straight", 0.06, false).exit_code == 0);
  REQUIRE(run(case_directory, folder / "split", 0.0301, false).exit_code == 0);
  REQUIRE(run(case_directory, folder / "split", 0.06, true).exit_code == 0);
  const scree::io::Frame straight = last_frame(folder / "straight");
  const scree::io::Frame split = last_frame(folder / "split");
  REQUIRE(std::stoi(straight.metadata_value("lost_total")) > 5);  // particles really were lost
  REQUIRE(straight.particle_count == split.particle_count);
  REQUIRE(straight.metadata_value("lost_total") == split.metadata_value("lost_total"));
  REQUIRE(straight.field("position").bytes == split.field("position").bytes);
  REQUIRE(straight.field("density").bytes == split.field("density").bytes);
}
