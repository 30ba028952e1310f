// In a fully periodic box without gravity, the pairwise-antisymmetric SPH forces conserve the
// total linear momentum (to float round-off), and mass is conserved exactly.
#include <catch2/catch.hpp>
#include <cmath>

#include "solver/backend/backend.hpp"
#include "test_particles.hpp"

namespace {

scree::Vector3d total_momentum(const scree::ParticleState& state, double mass) {
  scree::Vector3d sum{0, 0, 0};
  for (const auto& v : state.velocity) sum += mass * scree::to_double(v);
  return sum;
}

double momentum_scale(const scree::ParticleState& state, double mass) {
  double sum = 0.0;
  for (const auto& v : state.velocity) sum += mass * scree::norm(scree::to_double(v));
  return sum;
}

void run_periodic_box(int dimensions, const std::string& algorithm, const std::string& viscosity,
                      const std::string& diffusion) {
  scree::io::CaseParameters parameters =
      scree::testing::box_parameters(dimensions, dimensions == 2 ? 0.2 : 0.12, 0.01, true);
  parameters.step_algorithm = algorithm;
  parameters.viscosity_treatment = viscosity;
  parameters.viscosity = viscosity == "laminar" ? 1e-3 : 0.05;
  parameters.density_diffusion = diffusion;
  const scree::SolverSettings settings = scree::make_solver_settings(parameters);
  const scree::ParticleState initial = scree::testing::lattice_fluid(parameters, 0.2, 7);
  auto backend = scree::make_openmp_backend(settings);
  backend->load(initial);
  double time = 0.0;
  for (std::uint64_t step = 0; step < 60; ++step) time += backend->step(time, step).time_step;
  scree::ParticleState final_state;
  backend->store(final_state);

  const double mass = parameters.fluid_particle_mass;
  const scree::Vector3d before = total_momentum(initial, mass);
  const scree::Vector3d after = total_momentum(final_state, mass);
  const double scale = momentum_scale(initial, mass);
  INFO(dimensions << "D " << algorithm << " " << viscosity << " " << diffusion);
  REQUIRE(final_state.size() == initial.size());  // nothing lost, mass exactly conserved
  REQUIRE(std::abs(after.x - before.x) < 1e-5 * scale);
  REQUIRE(std::abs(after.y - before.y) < 1e-5 * scale);
  REQUIRE(std::abs(after.z - before.z) < 1e-5 * scale);
  // The flow really evolved (the test would pass trivially otherwise).
  double change = 0.0;
  for (std::size_t i = 0; i < final_state.size(); ++i)
    change += scree::norm(scree::to_double(final_state.velocity[i]));
  REQUIRE(std::abs(change * mass - scale) > 1e-3 * scale);
}

}  // namespace

TEST_CASE("periodic box conserves momentum", "[momentum]") {
  run_periodic_box(2, "symplectic", "artificial", "none");
  run_periodic_box(2, "verlet", "laminar", "molteni");
  run_periodic_box(3, "symplectic", "artificial", "fourtakas");
}
