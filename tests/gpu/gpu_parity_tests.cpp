// Backend parity: the CUDA backend runs the same physics as the OpenMP backend, so after 50 steps
// of the shipped cases both agree to float round-off (issue 3's tolerance: positions within
// 1e-3 dp, densities within 1e-4 relative, matched by particle id), and both apply the same
// lost-particle and NaN rules. Without a GPU every test prints "skipped: no GPU" and passes.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <limits>

#include "../solver/test_particles.hpp"
#include "gpu_test_support.hpp"
#include "solver/app/state_frames.hpp"
#include "solver/backend/cuda/cuda_backend.hpp"
#include "solver/physics/particle_kind.hpp"

using namespace scree;
using namespace scree::gpu_testing;

namespace {

constexpr int kParitySteps = 50;

void check_parity(const std::string& label, const io::CaseParameters& parameters,
                  const ParticleState& initial, int steps) {
  const SolverSettings settings = make_solver_settings(parameters);
  auto cpu = make_openmp_backend(settings);
  auto gpu = make_cuda_backend(settings);
  const RunRecord cpu_run = run_steps(*cpu, initial, steps);
  const RunRecord gpu_run = run_steps(*gpu, initial, steps);
  const StateDifference difference = compare_states(cpu_run.final_state, gpu_run.final_state);
  const double dp = parameters.dp;
  double time_step_difference = 0.0;
  for (std::size_t k = 0; k < std::min(cpu_run.time_steps.size(), gpu_run.time_steps.size()); ++k)
    time_step_difference =
        std::max(time_step_difference,
                 std::abs(cpu_run.time_steps[k] - gpu_run.time_steps[k]) / cpu_run.time_steps[k]);
  std::cout << label << ": " << initial.size() << " particles, " << steps
            << " steps: max |dx| = " << difference.maximum_position / dp
            << " dp, max |drho|/rho = " << difference.maximum_density
            << ", max |dv| = " << difference.maximum_velocity
            << " m/s, max relative dt difference = " << time_step_difference << " (" << gpu->name()
            << ", " << gpu->bytes_per_particle() << " B/particle)" << std::endl;
  INFO(label);
  REQUIRE_FALSE(cpu_run.non_finite);
  REQUIRE_FALSE(gpu_run.non_finite);
  REQUIRE(gpu_run.time_steps.size() == cpu_run.time_steps.size());
  CHECK(gpu_run.final_state.size() == cpu_run.final_state.size());
  CHECK(difference.missing == 0);
  CHECK(difference.compared == cpu_run.final_state.size());
  CHECK(gpu_run.lost_ids == cpu_run.lost_ids);
  CHECK(time_step_difference < 1e-4);
  CHECK(difference.maximum_position < 1e-3 * dp);
  CHECK(difference.maximum_density < 1e-4);
  // The run must have moved the fluid, or agreement proves nothing.
  const StateDifference moved = compare_states(initial, cpu_run.final_state);
  CHECK(moved.maximum_velocity > 1e-3);
}

void check_parity(const std::string& label, const io::CaseData& data, int steps) {
  check_parity(label, data.parameters, state_from_frame(data.particles), steps);
}

// A small closed box of fluid (8000 particles) for the lost-particle and NaN rules.
struct SmallCase {
  io::CaseParameters parameters = testing::box_parameters(3, 0.1, 0.005, false);
  ParticleState state = testing::lattice_fluid(parameters, 0.05, 11);
};

}  // namespace

TEST_CASE("GPU parity: 3D dam break (SPHERIC test 2), 50 steps", "[gpu][parity]") {
  if (skip_without_gpu("GPU parity: 3D dam break")) return;
  const io::CaseData data = load_shipped_case("dambreak3d", 0.02);
  REQUIRE(data.particles.particle_count > 100000);
  check_parity("dambreak3d dp=0.02", data, kParitySteps);
}

TEST_CASE("GPU parity: 2D hydrostatic tank, 50 steps (symplectic and Verlet)", "[gpu][parity]") {
  if (skip_without_gpu("GPU parity: 2D hydrostatic tank")) return;
  io::CaseData data = load_shipped_case("hydrostatic2d", 0.0);
  check_parity("hydrostatic2d symplectic", data, kParitySteps);
  // 50 Verlet steps include the decoupling step (VerletSteps = 40).
  data.parameters.step_algorithm = "verlet";
  data.parameters.verlet_steps = 40;
  check_parity("hydrostatic2d verlet", data, kParitySteps);
}

// Particle shifting (ShiftCoef -2, ShiftTFS 1.5): the 2D hydrostatic tank (walls and a free
// surface; its fluid stirred by a random velocity of 0.05 m/s so that the shift, proportional to
// |u|, acts) with Shifting full (symplectic and Verlet) and nobound, and a periodic box of fluid
// (no walls) with random velocities. Both scenes exist without gencase (SCREE_GPU_CASES holds
// hydrostatic2d).
TEST_CASE("GPU parity: particle shifting, 50 steps", "[gpu][parity]") {
  if (skip_without_gpu("GPU parity: particle shifting")) return;
  const io::CaseData tank = load_shipped_case("hydrostatic2d", 0.0);
  ParticleState stirred = state_from_frame(tank.particles);
  std::uint64_t random_state = 3;
  auto random_speed = [&] {
    return static_cast<float>(0.05 * (2.0 * testing::uniform_number(random_state) - 1.0));
  };
  for (std::size_t i = 0; i < stirred.size(); ++i) {
    if (!is_fluid(stirred.kind[i])) continue;
    stirred.velocity[i].x = random_speed();
    stirred.velocity[i].z = random_speed();
  }
  io::CaseParameters parameters = tank.parameters;
  parameters.shifting = "full";
  check_parity("hydrostatic2d shifting full, symplectic", parameters, stirred, kParitySteps);
  parameters.step_algorithm = "verlet";
  parameters.verlet_steps = 40;
  check_parity("hydrostatic2d shifting full, verlet", parameters, stirred, kParitySteps);
  parameters.step_algorithm = "symplectic";
  parameters.shifting = "nobound";
  check_parity("hydrostatic2d shifting nobound", parameters, stirred, kParitySteps);

  io::CaseParameters box = testing::box_parameters(2, 0.2, 0.005, true);
  box.shifting = "full";
  box.viscosity_treatment = "laminar";
  box.viscosity = 1e-3;
  box.density_diffusion = "molteni";
  check_parity("periodic box shifting full", box, testing::lattice_fluid(box, 0.3, 9),
               kParitySteps);
}

// Monaghan's artificial stress (TensileCorrection 0.2): a periodic box of fluid under tension
// (every density 0.2 % below rho0, so P < 0 everywhere, with random velocities), symplectic and
// Verlet, and with shifting full on top; and the stirred 2D hydrostatic tank of the shifting
// scene (walls, a free surface, the term only where the fluid's pressure is negative).
TEST_CASE("GPU parity: tensile correction, 50 steps", "[gpu][parity]") {
  if (skip_without_gpu("GPU parity: tensile correction")) return;
  io::CaseParameters box = testing::box_parameters(2, 0.2, 0.005, true);
  box.tensile_correction = 0.2;
  box.density_diffusion = "molteni";
  ParticleState stretched = testing::lattice_fluid(box, 0.3, 13);
  for (float& density : stretched.density)
    density = static_cast<float>(0.998 * box.reference_density);
  check_parity("periodic box under tension, tensile 0.2, symplectic", box, stretched, kParitySteps);
  box.step_algorithm = "verlet";
  box.verlet_steps = 40;
  check_parity("periodic box under tension, tensile 0.2, verlet", box, stretched, kParitySteps);
  box.step_algorithm = "symplectic";
  box.shifting = "full";
  check_parity("periodic box under tension, tensile 0.2 with shifting full", box, stretched,
               kParitySteps);

  const io::CaseData tank = load_shipped_case("hydrostatic2d", 0.0);
  ParticleState stirred = state_from_frame(tank.particles);
  std::uint64_t random_state = 5;
  for (std::size_t i = 0; i < stirred.size(); ++i) {
    if (!is_fluid(stirred.kind[i])) continue;
    stirred.velocity[i].x =
        static_cast<float>(0.05 * (2.0 * testing::uniform_number(random_state) - 1.0));
    stirred.velocity[i].z =
        static_cast<float>(0.05 * (2.0 * testing::uniform_number(random_state) - 1.0));
  }
  io::CaseParameters parameters = tank.parameters;
  parameters.tensile_correction = 0.2;
  check_parity("hydrostatic2d tensile 0.2", parameters, stirred, kParitySteps);
}

TEST_CASE("GPU parity: the same particles are lost, for the same reasons", "[gpu][parity]") {
  if (skip_without_gpu("GPU parity: lost particles")) return;
  SmallCase small;
  const float escape_speed = static_cast<float>(3.0 * small.parameters.speed_of_sound);
  std::size_t fast = 0, dense = 0;
  for (std::size_t i = 0; i < small.state.size(); ++i) {
    if (small.state.position[i].x > 0.1 - 0.005 && i % 7 == 0) {  // outermost layer in x
      small.state.velocity[i].x = escape_speed;
      ++fast;
    } else if (i % 997 == 5) {
      small.state.density[i] = 1400.0f;  // above RhopOutMax = 1300
      ++dense;
    }
  }
  REQUIRE(fast > 0);
  REQUIRE(dense > 0);
  const SolverSettings settings = make_solver_settings(small.parameters);
  auto cpu = make_openmp_backend(settings);
  auto gpu = make_cuda_backend(settings);
  const RunRecord cpu_run = run_steps(*cpu, small.state, 5);
  const RunRecord gpu_run = run_steps(*gpu, small.state, 5);
  std::cout << "lost particles: CPU " << cpu_run.lost_ids.size() << ", GPU "
            << gpu_run.lost_ids.size() << " (" << fast << " launched out, " << dense
            << " too dense)" << std::endl;
  CHECK(cpu_run.lost_ids.size() >= fast + dense);
  CHECK(gpu_run.lost_ids == cpu_run.lost_ids);
  CHECK(gpu_run.lost_steps == cpu_run.lost_steps);
  CHECK(gpu_run.final_state.size() == cpu_run.final_state.size());
  CHECK(gpu->particle_count() == cpu->particle_count());
  const StateDifference difference = compare_states(cpu_run.final_state, gpu_run.final_state);
  CHECK(difference.missing == 0);
  CHECK(difference.maximum_position < 1e-3 * small.parameters.dp);
}

TEST_CASE("GPU parity: a NaN is reported for the same particle", "[gpu][parity]") {
  if (skip_without_gpu("GPU parity: NaN report")) return;
  SmallCase small;
  const std::size_t poisoned = small.state.size() / 2 + 17;
  small.state.velocity[poisoned].z = std::numeric_limits<float>::quiet_NaN();
  const SolverSettings settings = make_solver_settings(small.parameters);
  auto cpu = make_openmp_backend(settings);
  auto gpu = make_cuda_backend(settings);
  const RunRecord cpu_run = run_steps(*cpu, small.state, 3);
  const RunRecord gpu_run = run_steps(*gpu, small.state, 3);
  std::cout << "NaN report: CPU id " << cpu_run.non_finite_id << " (" << cpu_run.non_finite_what
            << "), GPU id " << gpu_run.non_finite_id << " (" << gpu_run.non_finite_what << ")"
            << std::endl;
  REQUIRE(cpu_run.non_finite);
  REQUIRE(gpu_run.non_finite);
  CHECK(gpu_run.non_finite_step == cpu_run.non_finite_step);
  CHECK(gpu_run.non_finite_id == cpu_run.non_finite_id);
  CHECK(gpu_run.non_finite_what == cpu_run.non_finite_what);
}
