// Runs that go wrong stop with a message naming the particle, place and fix, keep every frame
// already written, and say so in run.json; particles leaving the domain are removed and counted.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/app/simulation_run.hpp"
#include "solver/app/state_frames.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/case_directory.hpp"
#include "test_particles.hpp"

namespace {

namespace fs = std::filesystem;

struct FailureCase {
  scree::io::CaseParameters parameters;
  scree::ParticleState particles;
};

// A 2D block of still fluid 0.1 m wide, falling freely (no walls) in a tall domain.
FailureCase falling_block() {
  FailureCase made;
  scree::io::CaseParameters& p = made.parameters;
  p = scree::testing::box_parameters(2, 0.1, 0.01, false);
  p.gravity = {0.0, 0.0, -9.81};
  made.particles = scree::testing::lattice_fluid(p, 0.0, 1);  // 10 x 10 in [0, 0.1]^2
  p.domain_min = {-0.05, 0.0, -0.05};
  p.domain_max = {0.15, 0.0, 0.12};
  p.time_out = 0.01;
  p.time_max = 0.3;
  for (auto& density : made.particles.density) density = 1000.0f;
  return made;
}

std::string write_case(const fs::path& folder, const FailureCase& made) {
  const scree::SolverSettings settings = scree::make_solver_settings(made.parameters);
  scree::io::CaseData data;
  data.parameters = made.parameters;
  data.particles = scree::frame_from_state(made.particles, settings);
  fs::remove_all(folder);
  scree::io::write_case_directory((folder / "case").string(), data);
  return (folder / "case").string();
}

scree::RunResult run(const std::string& case_directory, const fs::path& output) {
  scree::RunOptions options;
  options.case_directory = case_directory;
  options.output_directory = output.string();
  options.quiet = true;
  std::ostringstream log;
  return scree::run_simulation(options, log);
}

void require_frames_readable(const fs::path& output) {
  int frames = 0;
  for (const auto& entry : fs::directory_iterator(output / "frames")) {
    REQUIRE_NOTHROW(scree::io::read_frame(entry.path().string()));
    ++frames;
  }
  REQUIRE(frames >= 1);
}

}  // namespace

TEST_CASE("particles that leave the domain are removed, counted and logged", "[failure]") {
  FailureCase made = falling_block();
  made.parameters.max_lost_fraction = 1.0;  // let the whole block fall out
  const fs::path folder = fs::temp_directory_path() / "scree_lost_particles";
  const scree::RunResult result = run(write_case(folder, made), folder / "out");
  REQUIRE(result.exit_code == 0);
  const std::string summary = scree::io::read_whole_file((folder / "out" / "run.json").string());
  REQUIRE_THAT(summary, Catch::Contains("\"particles_lost\": 100,"));
  REQUIRE_THAT(summary, Catch::Contains("\"particles_final\": 0,"));
  std::ifstream log(folder / "out" / "lost_particles.csv");
  std::string line;
  int rows = -1;  // header
  while (std::getline(log, line)) {
    if (rows >= 0) REQUIRE_THAT(line, Catch::Contains("left_domain"));
    ++rows;
  }
  REQUIRE(rows == 100);
  require_frames_readable(folder / "out");
}

TEST_CASE("losing more than MaxLostFraction stops the run with a clear message", "[failure]") {
  FailureCase made = falling_block();
  made.parameters.max_lost_fraction = 0.05;
  const fs::path folder = fs::temp_directory_path() / "scree_too_many_lost";
  const scree::RunResult result = run(write_case(folder, made), folder / "out");
  REQUIRE(result.exit_code == 2);
  REQUIRE(result.status == "unstable");
  REQUIRE_THAT(result.message, Catch::Contains("fluid particles lost") &&
                                   Catch::Contains("left the domain") &&
                                   Catch::Contains("Enlarge the domain"));
  REQUIRE_THAT(scree::io::read_whole_file((folder / "out" / "run.json").string()),
               Catch::Contains("\"status\": \"unstable\""));
  require_frames_readable(folder / "out");
  REQUIRE(fs::exists(folder / "out" / "failure.bin"));
}

TEST_CASE("a NaN stops the run naming the particle", "[failure]") {
  FailureCase made = falling_block();
  made.particles.velocity[37].x = std::nanf("");
  const fs::path folder = fs::temp_directory_path() / "scree_nan";
  const scree::RunResult result = run(write_case(folder, made), folder / "out");
  REQUIRE(result.exit_code == 2);
  REQUIRE_THAT(result.message, Catch::Contains("particle ") && Catch::Contains("NaN") &&
                                   Catch::Contains("CFLnumber"));
  require_frames_readable(folder / "out");
}

TEST_CASE("a time step stuck at DtMin stops the run", "[failure]") {
  FailureCase made = falling_block();
  // DtMin above what the CFL condition allows (0.2 h / c0 = 4e-4 s): every step is clamped.
  made.parameters.dt_min = 1e-3;
  made.parameters.dt_min_max_steps = 3;
  const fs::path folder = fs::temp_directory_path() / "scree_dt_min";
  const scree::RunResult result = run(write_case(folder, made), folder / "out");
  REQUIRE(result.exit_code == 2);
  REQUIRE_THAT(result.message, Catch::Contains("DtMin") && Catch::Contains("3 steps"));
}
