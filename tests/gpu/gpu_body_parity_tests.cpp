// Backend parity with moving rigid bodies and DCDEM contacts: the CUDA backend runs the same
// body algorithm as the OpenMP backend (same predictor/corrector, DEM sub-steps, contact springs
// and commit rules, through the same HOSTDEVICE functions), so after N steps of small scenes both
// agree to float round-off: same dt and sub-step sequence, body states and particle positions
// within a small fraction of dp. Scenes (built in memory with tests/bodies/dem_scene.hpp):
//   * a steel sphere dropping obliquely, spinning, on a steel wall with friction (the contact
//     bound joining dt directly, and through DEM sub-steps);
//   * two spheres colliding off-centre (body-body contacts, sub-stepped);
//   * a dense cube settling on the floor of a small water tank (fluid-body coupling and
//     wall contacts in one step).
// Without a GPU every test prints "skipped: no GPU" and passes.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "../bodies/dem_scene.hpp"
#include "gpu_test_support.hpp"
#include "solver/app/state_frames.hpp"
#include "solver/backend/cuda/cuda_backend.hpp"
#include "solver/physics/particle_kind.hpp"

using namespace scree;
using namespace scree::gpu_testing;
using scree::testing::DemSceneBuilder;
using scree::testing::LatticeBox;
using scree::testing::seed_material;

namespace {

struct InitialMotion {
  std::uint32_t body;
  Vector3d velocity;
  Vector3d angular_velocity;
};

struct BodyRunRecord {
  std::vector<double> time_steps;
  std::vector<int> substeps;
  std::uint64_t contact_overflow = 0;
  bool non_finite = false;
  bool touched = false;  // some body had contacts at some step
  bodies::BodySystem bodies;
  ParticleState particles;
};

// The scene's initial state with the bodies' initial motion (particles get the rigid velocity).
void apply_motion(bodies::BodySystem& system, ParticleState& state,
                  const std::vector<InitialMotion>& motions) {
  for (const InitialMotion& motion : motions) {
    RigidBodyState& body = system.states[motion.body];
    body.velocity = motion.velocity;
    body.angular_velocity = motion.angular_velocity;
    for (std::size_t i = 0; i < state.size(); ++i) {
      if (particle_type(state.kind[i]) != ParticleType::body ||
          particle_body_index(state.kind[i]) != motion.body)
        continue;
      const Vector3d arm = state.position[i] - body.centre;
      state.velocity[i] = to_float(body.velocity + cross(body.angular_velocity, arm));
    }
  }
}

BodyRunRecord run_scene(Backend& backend, const io::CaseData& data,
                        const std::vector<InitialMotion>& motions, int steps) {
  bodies::BodySystem system = bodies::make_body_system(data);
  ParticleState initial = state_from_frame(data.particles);
  apply_motion(system, initial, motions);
  BodyRunRecord record;
  backend.load_bodies(system);
  backend.load(initial);
  double time = 0.0;
  for (int step = 0; step < steps; ++step) {
    const StepReport report = backend.step(time, static_cast<std::uint64_t>(step));
    time += report.time_step;
    record.time_steps.push_back(report.time_step);
    record.substeps.push_back(report.dem_substeps);
    record.contact_overflow += report.contact_overflow;
    if (report.non_finite) {
      record.non_finite = true;
      break;
    }
    backend.store_bodies(system);
    for (const float weight : system.contact_weight)
      if (weight > 0.0f) record.touched = true;
  }
  backend.store_bodies(system);
  record.bodies = system;
  backend.store(record.particles);
  return record;
}

struct BodyDifference {
  double centre = 0.0;            // m
  double velocity = 0.0;          // m/s
  double angular_velocity = 0.0;  // rad/s
  double orientation = 0.0;       // |q_cpu - q_gpu| (sign-aligned)
  double spring = 0.0;            // max |s_cpu - s_gpu| over the contact records (m)
  std::size_t partner_mismatches = 0;
};

BodyDifference compare_bodies(const bodies::BodySystem& a, const bodies::BodySystem& b) {
  BodyDifference d;
  for (std::size_t k = 0; k < a.body_count(); ++k) {
    const RigidBodyState& s = a.states[k];
    const RigidBodyState& t = b.states[k];
    d.centre = std::max(d.centre, norm(s.centre - t.centre));
    d.velocity = std::max(d.velocity, norm(s.velocity - t.velocity));
    d.angular_velocity =
        std::max(d.angular_velocity, norm(s.angular_velocity - t.angular_velocity));
    const double sign = s.orientation.w * t.orientation.w + s.orientation.x * t.orientation.x +
                                    s.orientation.y * t.orientation.y +
                                    s.orientation.z * t.orientation.z <
                                0
                            ? -1.0
                            : 1.0;
    const double dq = std::sqrt(std::pow(s.orientation.w - sign * t.orientation.w, 2) +
                                std::pow(s.orientation.x - sign * t.orientation.x, 2) +
                                std::pow(s.orientation.y - sign * t.orientation.y, 2) +
                                std::pow(s.orientation.z - sign * t.orientation.z, 2));
    d.orientation = std::max(d.orientation, dq);
  }
  for (std::size_t k = 0; k < a.contacts.size() && k < b.contacts.size(); ++k) {
    if (a.contacts[k].partner != b.contacts[k].partner) ++d.partner_mismatches;
    const double sx = a.contacts[k].spring_x - b.contacts[k].spring_x;
    const double sy = a.contacts[k].spring_y - b.contacts[k].spring_y;
    const double sz = a.contacts[k].spring_z - b.contacts[k].spring_z;
    d.spring = std::max(d.spring, std::sqrt(sx * sx + sy * sy + sz * sz));
  }
  return d;
}

// CPU (one thread) and GPU runs of the scene; checks that they agree to round-off.
void check_body_parity(const std::string& label, const io::CaseData& data,
                       const std::vector<InitialMotion>& motions, int steps,
                       bool with_contacts = true) {
  const SolverSettings settings = make_solver_settings(data.parameters);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  auto cpu = make_openmp_backend(settings);
  const BodyRunRecord cpu_run = run_scene(*cpu, data, motions, steps);
  omp_set_num_threads(threads);
  auto gpu = make_cuda_backend(settings);
  const BodyRunRecord gpu_run = run_scene(*gpu, data, motions, steps);

  const double dp = data.parameters.dp;
  double time_step_difference = 0.0;
  for (std::size_t k = 0; k < std::min(cpu_run.time_steps.size(), gpu_run.time_steps.size()); ++k)
    time_step_difference =
        std::max(time_step_difference,
                 std::abs(cpu_run.time_steps[k] - gpu_run.time_steps[k]) / cpu_run.time_steps[k]);
  const BodyDifference body = compare_bodies(cpu_run.bodies, gpu_run.bodies);
  const StateDifference particles = compare_states(cpu_run.particles, gpu_run.particles);
  // The motion the agreement is measured against.
  const bodies::BodySystem start = bodies::make_body_system(data);
  double travelled = 0.0, speed = 0.0, spin = 0.0;
  for (std::size_t k = 0; k < start.body_count(); ++k) {
    travelled = std::max(travelled, norm(cpu_run.bodies.states[k].centre - start.states[k].centre));
    speed = std::max(speed, norm(cpu_run.bodies.states[k].velocity));
    spin = std::max(spin, norm(cpu_run.bodies.states[k].angular_velocity));
  }
  for (const InitialMotion& motion : motions) {
    speed = std::max(speed, norm(motion.velocity));
    spin = std::max(spin, norm(motion.angular_velocity));
  }
  // Rotation is measured by the velocity it gives the body's particles: |Omega| times the
  // largest offset from the centre.
  double extent = 0.0;
  for (const Vector3f& offset : start.member_offsets)
    extent = std::max(extent, static_cast<double>(norm(offset)));
  const double velocity_scale = speed + spin * extent;
  int cpu_substeps = 0, gpu_substeps = 0, substep_mismatches = 0;
  for (std::size_t k = 0; k < std::min(cpu_run.substeps.size(), gpu_run.substeps.size()); ++k) {
    cpu_substeps += cpu_run.substeps[k];
    gpu_substeps += gpu_run.substeps[k];
    if (cpu_run.substeps[k] != gpu_run.substeps[k]) ++substep_mismatches;
  }
  std::printf(
      "%s: %zu particles, %zu bodies, %d steps (%d / %d DEM sub-steps CPU / GPU), travelled "
      "%.3g dp: max |dx_body| = %.3g dp, |dv_body| = %.3g m/s (of %.3g), |dOmega| = %.3g rad/s "
      "(of %.3g; x extent %.3g m/s), |dq| = %.3g, |ds| = %.3g dp, partner mismatches %zu; "
      "particles: max |dx| = "
      "%.3g dp, |dv| = %.3g m/s, |drho|/rho = %.3g; max relative dt difference %.3g; contact "
      "overflow %llu / %llu (%s, %.1f B/particle)\n",
      label.c_str(), cpu_run.particles.size(), start.body_count(), steps, cpu_substeps,
      gpu_substeps, travelled / dp, body.centre / dp, body.velocity, speed, body.angular_velocity,
      spin, body.angular_velocity * extent, body.orientation, body.spring / dp,
      body.partner_mismatches, particles.maximum_position / dp, particles.maximum_velocity,
      particles.maximum_density, time_step_difference,
      static_cast<unsigned long long>(cpu_run.contact_overflow),
      static_cast<unsigned long long>(gpu_run.contact_overflow), gpu->name().c_str(),
      gpu->bytes_per_particle());
  std::fflush(stdout);
  INFO(label);
  REQUIRE_FALSE(cpu_run.non_finite);
  REQUIRE_FALSE(gpu_run.non_finite);
  REQUIRE(gpu_run.time_steps.size() == cpu_run.time_steps.size());
  CHECK(cpu_run.touched == with_contacts);  // the scene must exercise the contacts (or none)
  CHECK(gpu_run.touched == with_contacts);
  CHECK(substep_mismatches == 0);
  CHECK(time_step_difference < 1e-3);
  CHECK(gpu_run.contact_overflow == cpu_run.contact_overflow);
  CHECK(particles.missing == 0);
  CHECK(particles.compared == cpu_run.particles.size());
  // Round-off, not physics. The CUDA backend divides and takes square roots in float with the
  // hardware's approximations (SCREE_CUDA_FAST_DIVISION, 2 ulp against the CPU's 0.5), and the
  // fluid passes amplify the difference over the steps: on an H200 (2026-12-21) the floating
  // block's centre differed by 6.7e-6 dp, its velocity by 2.3e-5 of the rigid velocity scale,
  // its orientation by 2.5e-7, its particles by 7.3e-5 dp, the block in the tank's time step by
  // 1.04e-4; with IEEE division (an H100, the same scenes) each was 9 to 44 times smaller.
  // Bounds: 1e-5 of the motion (plus a floor of 1e-5 dp) for the body centres, 1e-4 of the
  // largest rigid velocity (|V| + |Omega| x extent) for the velocities and the angular velocity
  // times the extent, 1e-6 for the orientation, and issue 3's fluid tolerances (1e-3 dp, 1e-4 of
  // the density) for every particle.
  CHECK(body.centre <= 1e-5 * travelled + 1e-5 * dp);
  CHECK(body.velocity <= 1e-4 * velocity_scale + 1e-9);
  CHECK(body.angular_velocity * extent <= 1e-4 * velocity_scale + 1e-9);
  CHECK(body.orientation <= 1e-6);
  CHECK(body.spring <= 1e-5 * dp);
  CHECK(body.partner_mismatches == 0);
  CHECK(particles.maximum_position <= 1e-3 * dp);
  CHECK(particles.maximum_density <= 1e-4);
  // The run must have moved the bodies, or agreement proves nothing.
  CHECK(travelled > 0.01 * dp);
}

constexpr double kDp = 0.002;

io::CaseData sphere_on_wall(int substeps_max) {
  const io::MaterialRecord steel = seed_material("steel", 0.4);
  DemSceneBuilder scene(kDp, {-0.03, -0.03, -0.01}, {0.03, 0.03, 0.05});
  scene.parameters().rigid_substeps_max = substeps_max;
  scene.set_gravity({0.0, 0.0, -9.81});
  scene.materials().materials = {steel};
  scene.materials().wall_material = steel.name;
  scene.add_wall({{-0.02, -0.02, -kDp}, {0.02, 0.02, 0.0}});
  const double radius = 4 * kDp;
  const Vector3d centre{0.0, 0.0, radius + kDp};
  scene.add_body(
      {centre - Vector3d{radius, radius, radius}, centre + Vector3d{radius, radius, radius}},
      steel.name, steel.density,
      [&](const Vector3d& p) { return norm(p - centre) <= radius + 1e-9; }, {0.0, 0.0, 0.02 * kDp});
  return scene.build();
}

io::CaseData two_spheres() {
  io::MaterialRecord aluminium = seed_material("aluminium", 0.3);
  DemSceneBuilder scene(kDp, {-0.04, -0.03, -0.03}, {0.04, 0.03, 0.03});
  scene.parameters().rigid_substeps_max = 20;
  scene.materials().materials = {aluminium};
  scene.materials().wall_material = aluminium.name;
  const double radius = 4 * kDp;
  for (const double side : {-1.0, 1.0}) {
    const Vector3d centre{side * radius, 0.0, 0.0};  // nearest particles 1.42 dp apart
    scene.add_body(
        {centre - Vector3d{radius, radius, radius}, centre + Vector3d{radius, radius, radius}},
        aluminium.name, aluminium.density,
        [&](const Vector3d& p) { return norm(p - centre) <= radius + 1e-9; },
        {side * 0.15 * kDp, side * 0.7 * kDp, side * 0.2 * kDp});
  }
  return scene.build();
}

// A 4 x 4 x 3 particle block of density 2000 just above the floor of a tank of water 7 dp deep
// (or, `floating`, of density 500 and 2 dp higher, moved by the fluid alone: RigidAlgorithm sph).
io::CaseData cube_in_tank(bool floating = false) {
  const double dp = 0.005;
  io::MaterialRecord soft;
  soft.name = "soft";
  soft.young_modulus = 5e7;
  soft.poisson_ratio = 0.3;
  soft.restitution = 0.6;
  soft.kinetic_friction = 0.4;
  soft.static_friction = 0.5;
  soft.density = floating ? 500 : 2000;
  DemSceneBuilder scene(dp, {-0.03, -0.03, -0.03}, {0.12, 0.12, 0.1});
  scene.set_gravity({0.0, 0.0, -9.81});
  scene.parameters().speed_of_sound = 10.0 * std::sqrt(9.81 * 0.04);
  scene.parameters().eos_b = scene.parameters().speed_of_sound * scene.parameters().speed_of_sound *
                             scene.parameters().reference_density / scene.parameters().gamma;
  scene.parameters().rigid_substeps_max = 10;
  if (floating) scene.parameters().rigid_algorithm = "sph";
  scene.materials().materials = {soft};
  scene.materials().wall_material = soft.name;
  const double side = 0.08;  // interior [0, 0.08]^2, fluid 0 <= z <= 0.035
  scene.add_wall({{-2 * dp, -2 * dp, -2 * dp}, {side + 2 * dp, side + 2 * dp, -dp}});
  scene.add_wall({{-2 * dp, -2 * dp, 0.0}, {-dp, side + 2 * dp, 0.06}});
  scene.add_wall({{side + dp, -2 * dp, 0.0}, {side + 2 * dp, side + 2 * dp, 0.06}});
  scene.add_wall({{0.0, -2 * dp, 0.0}, {side, -dp, 0.06}});
  scene.add_wall({{0.0, side + dp, 0.0}, {side, side + 2 * dp, 0.06}});
  const double surface = 0.035 + 0.5 * dp;
  const double a = 0.03, b = 0.045;  // cube lattice x, y in [a, b], z in [0, 3 dp] + shift
  scene.add_fluid({{0.0, 0.0, 0.0}, {a - dp, side, 0.035}}, surface);
  scene.add_fluid({{b + dp, 0.0, 0.0}, {side, side, 0.035}}, surface);
  scene.add_fluid({{a, 0.0, 0.0}, {b, a - dp, 0.035}}, surface);
  scene.add_fluid({{a, b + dp, 0.0}, {b, side, 0.035}}, surface);
  const double lift = floating ? 2 * dp : 0.0;
  scene.add_fluid({{a, a, 0.0}, {b, b, lift - dp}}, surface);  // empty unless floating
  scene.add_fluid({{a, a, 3 * dp + lift}, {b, b, 0.035}}, surface);
  // Three layers, the lowest 0.03 dp above touching the floor tiles (z = 0 is dp above them).
  scene.add_body({{a, a, dp}, {b, b, 3 * dp}}, soft.name, soft.density, {},
                 {0.0, 0.0, 0.03 * dp - dp + lift});
  return scene.build();
}

}  // namespace

TEST_CASE("GPU body parity: a sphere dropping obliquely on a wall with friction",
          "[gpu][parity][bodies]") {
  if (skip_without_gpu("GPU body parity: sphere on a wall")) return;
  const std::vector<InitialMotion> motion{{0, {0.4, 0.1, -0.8}, {0.0, 30.0, 5.0}}};
  // The contact bound joins dt directly (RigidSubstepsMax = 1): ~30 steps through the contact.
  check_body_parity("sphere on wall, RigidSubstepsMax=1", sphere_on_wall(1), motion, 150);
  // Sub-stepped: the fluid dt held, the contact resolved in DEM sub-steps.
  check_body_parity("sphere on wall, RigidSubstepsMax=50", sphere_on_wall(50), motion, 40);
}

TEST_CASE("GPU body parity: two spheres colliding off-centre", "[gpu][parity][bodies]") {
  if (skip_without_gpu("GPU body parity: two spheres")) return;
  const std::vector<InitialMotion> motion{{0, {1.0, 0.0, 0.0}, {0.0, 0.0, 10.0}},
                                          {1, {-1.0, 0.0, 0.0}, {5.0, 0.0, 0.0}}};
  check_body_parity("two spheres", two_spheres(), motion, 160);
}

TEST_CASE("GPU body parity: a cube settling in a water tank", "[gpu][parity][bodies]") {
  if (skip_without_gpu("GPU body parity: cube in a tank")) return;
  check_body_parity("cube in tank", cube_in_tank(), {{0, {0.0, 0.0, -0.05}, {0.0, 0.0, 0.0}}}, 150);
}

TEST_CASE("GPU body parity: a light block moved by the water alone (RigidAlgorithm sph)",
          "[gpu][parity][bodies]") {
  if (skip_without_gpu("GPU body parity: floating block")) return;
  check_body_parity("floating block (sph)", cube_in_tank(true),
                    {{0, {0.02, 0.0, 0.05}, {0.0, 0.0, 2.0}}}, 150, false);
}
