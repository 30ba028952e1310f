// The cases shipped in cases/ parse, build and give the expected particle counts.
#include <cmath>
#include <filesystem>

#include "gencase/parameter_resolution.hpp"
#include "gencase_test_support.hpp"
#include "solver/io/case_directory.hpp"

using namespace scree::gencase;

namespace {

std::string case_file(const std::string& name) {
  return std::string(SCREE_SOURCE_DIR) + "/cases/" + name + "/case.xml";
}

GeneratedCase generate_shipped(const std::string& name, const ReadOptions& options = {}) {
  const CaseDescription description = read_case_xml(case_file(name), options);
  return build_case(description);
}

}  // namespace

TEST_CASE("cases/dambreak2d: Martin & Moyce, a = 0.05715, dp = a/40", "[gencase][cases]") {
  const GeneratedCase generated = generate_shipped("dambreak2d");
  const auto& p = generated.data.parameters;
  const double a = 0.05715;
  CHECK(p.dimensions == 2);
  CHECK(p.dp == Approx(a / 40));
  CHECK(p.fluid_count == 40 * 80);  // a wide, 2a high
  CHECK(p.boundary_count == 356 * 178 - 350 * 175);
  CHECK(p.fluid_height == Approx(2 * a));
  // TimeMax covers T = t sqrt(2 g / a) up to 3.5.
  CHECK(p.time_max * std::sqrt(2 * 9.81 / a) >= 3.5);
  CHECK(p.time_out == Approx(0.002));
  // A coarser resolution for the validation study: the domain still holds the walls.
  ReadOptions coarse;
  coarse.dp_override = a / 10;
  const GeneratedCase coarse_case = generate_shipped("dambreak2d", coarse);
  CHECK(coarse_case.data.parameters.fluid_count == 10 * 20);
  CHECK(coarse_case.data.parameters.dp == Approx(a / 10));
}

TEST_CASE("cases/hydrostatic2d: 0.6 m tank, 0.3 m of water at hydrostatic density",
          "[gencase][cases]") {
  const GeneratedCase generated = generate_shipped("hydrostatic2d");
  const auto& p = generated.data.parameters;
  CHECK(p.fluid_count == 48 * 24);
  CHECK(p.fluid_height == Approx(0.3));
  CHECK(p.speed_of_sound == Approx(10 * std::sqrt(9.81 * 0.3)));
  CHECK(p.gravity_ramp_time == Approx(0.5));
  CHECK(p.time_max == Approx(12));
  CHECK(p.hdp == Approx(1.5));
  CHECK(p.density_diffusion == "none");
  CHECK(p.viscosity == Approx(0.05));
  const auto densities = generated.data.particles.get_field<float>("density", 1);
  // The deepest fluid particle (lattice order: the first fluid one) is the densest.
  const float bottom = densities[p.boundary_count];
  CHECK(bottom == Approx(hydrostatic_density(p, 0.3 - 0.5 * p.dp)).epsilon(1e-6));
  CHECK(bottom > densities.back());
}

TEST_CASE("cases/dambreak3d: SPHERIC test 2 at dp = 0.02", "[gencase][cases]") {
  const GeneratedCase generated = generate_shipped("dambreak3d");
  const auto& p = generated.data.parameters;
  CHECK(p.dimensions == 3);
  CHECK(p.fluid_count == 61 * 50 * 28);
  // Tank walls, open top, 3 layers: (161 + 6) x (50 + 6) x (50 + 3) minus the inner 161 x 50 x 50;
  // plus the solid obstacle 8 x 20 x 8.
  CHECK(generated.statistics.particles_per_box[0] == 167 * 56 * 53 - 161 * 50 * 50);
  CHECK(generated.statistics.particles_per_box[1] == 8 * 20 * 8);
  CHECK(p.boundary_count == 167 * 56 * 53 - 161 * 50 * 50 + 8 * 20 * 8);
  CHECK(p.time_max == Approx(1.5));
  CHECK(p.time_out == Approx(0.02));
}

TEST_CASE("a generated case round-trips through the case directory", "[gencase][cases]") {
  const GeneratedCase generated = generate_shipped("dambreak2d");
  const auto folder = std::filesystem::temp_directory_path() / "scree_gencase_roundtrip";
  std::filesystem::remove_all(folder);
  scree::io::write_case_directory(folder.string(), generated.data);
  const scree::io::CaseData read = scree::io::read_case_directory(folder.string());
  CHECK(read.parameters.fluid_count == generated.data.parameters.fluid_count);
  CHECK(read.parameters.speed_of_sound == generated.data.parameters.speed_of_sound);
  CHECK(read.particles.get_field<double>("position", 3) ==
        generated.data.particles.get_field<double>("position", 3));
  CHECK(read.particles.get_field<float>("velocity", 3) ==
        std::vector<float>(3 * read.particles.particle_count, 0.0f));
  std::filesystem::remove_all(folder);
}
