// Dry normal impacts of spheres made of particles on a wall of particles (issue: the seed's DEM
// table, e in 3 % at every impact speed; with e = 1, the Hertz contact time within 5 % and the
// kinetic energy within 1 %). The sphere is the lattice points within R = 5 dp of a lattice point,
// so it meets the wall with its single lowest particle: the particle-level contact has
// R* = (dp/2)(dp/2)/dp = dp/4 and m* = the sphere's mass (the wall is immobile), and
// E* = [(1 - nu^2)/E] / 2 ... against a wall of the same material.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "dem_scene.hpp"
#include "solver/bodies/restitution_damping.hpp"

using namespace scree;
using namespace scree::testing;

namespace {

constexpr double kDp = 0.002;
constexpr double kRadius = 5 * kDp;

struct ImpactResult {
  double restitution = 0.0;
  double contact_time = 0.0;
  double energy_ratio = 0.0;
  double mass = 0.0;
  int substeps = 0;
};

io::CaseData sphere_on_wall(const io::MaterialRecord& material, int substeps_max) {
  DemSceneBuilder scene(kDp, {-0.03, -0.03, -0.01}, {0.03, 0.03, 0.05});
  scene.parameters().rigid_substeps_max = substeps_max;
  scene.materials().materials = {material};
  scene.materials().wall_material = material.name;
  scene.add_wall({{-0.02, -0.02, -kDp}, {0.02, 0.02, 0.0}});  // two layers, top at z = 0
  // The sphere of lattice points around a lattice point, lifted so that its lowest particle is
  // 0.02 dp from touching the wall.
  const Vector3d centre{0.0, 0.0, kRadius + kDp};
  scene.add_body(
      {centre - Vector3d{kRadius, kRadius, kRadius}, centre + Vector3d{kRadius, kRadius, kRadius}},
      material.name, material.density,
      [&](const Vector3d& p) { return norm(p - centre) <= kRadius + 1e-9; },
      {0.0, 0.0, 0.02 * kDp});
  return scene.build();
}

ImpactResult impact(const io::MaterialRecord& material, double speed, int substeps_max = 200) {
  const io::CaseData data = sphere_on_wall(material, substeps_max);
  SceneRun run(data);
  run.set_body_velocity(0, {0.0, 0.0, -speed});
  ImpactResult result;
  result.mass = run.bodies().inertia[0].mass;
  bool touched = false;
  // Free flight until the lowest particle is dp above the wall's top: contact starts at
  // t = 0.02 dp / v, and ends when the centre is back at that height (interpolated in the free
  // flight after the rebound), so the duration does not depend on the step size.
  const double touch_time = 0.02 * kDp / speed;
  const double touch_height = run.bodies().states[0].centre.z - 0.02 * kDp;
  for (int step = 0; step < 20000; ++step) {
    const StepReport report = run.step();
    result.substeps = std::max(result.substeps, report.dem_substeps);
    const bodies::BodySystem& system = run.bodies();
    const bool touching = system.contact_weight[0] > 0.0f;
    if (touching) touched = true;
    if (touched && !touching) {
      const RigidBodyState& s = system.states[0];
      result.restitution = s.velocity.z / speed;
      result.contact_time = run.time() - (s.centre.z - touch_height) / s.velocity.z - touch_time;
      result.energy_ratio = squared_norm(s.velocity) / (speed * speed);
      return result;
    }
  }
  FAIL("the sphere never left the wall");
  return result;
}

// Hertz: t_c = 2.868 (m*^2 / (R* E*^2 v))^{1/5}.
double hertz_contact_time(const io::MaterialRecord& material, double mass, double speed) {
  const double effective_modulus =
      1.0 /
      (2.0 * (1.0 - material.poisson_ratio * material.poisson_ratio) / material.young_modulus);
  const double radius = kDp / 4.0;
  return 2.868 *
         std::pow(mass * mass / (radius * effective_modulus * effective_modulus * speed), 0.2);
}

}  // namespace

TEST_CASE("the calibrated damping reproduces the reference table", "[bodies][dem]") {
  // ../shared/reference/dem/hertz_normal_impact.md (integration of x'' = -x^1.5 - c x^0.25 x').
  const double table[][2] = {{0.95, 0.0369}, {0.85, 0.1196}, {0.75, 0.2173},
                             {0.60, 0.4044}, {0.40, 0.7927}, {0.20, 1.635}};
  for (const auto& row : table) {
    CHECK(bodies::damping_for_restitution(row[0]) == Approx(row[1]).epsilon(2e-3));
    CHECK(bodies::restitution_for_damping(row[1]) == Approx(row[0]).epsilon(2e-3));
  }
  CHECK(bodies::damping_for_restitution(1.0) == 0.0);
  CHECK_THROWS(bodies::damping_for_restitution(0.0));
  CHECK_THROWS(bodies::damping_for_restitution(1.1));
}

TEST_CASE("sphere impacts come out with the requested restitution at every speed",
          "[bodies][dem][validation]") {
  std::printf("material   speed  e_asked  e_obtained  error   contact_time  substeps\n");
  for (const char* name : {"steel", "aluminium", "lead"}) {
    const io::MaterialRecord material = seed_material(name);
    for (const double speed : {0.1, 0.5, 1.0, 2.0, 5.0}) {
      const ImpactResult result = impact(material, speed);
      const double error = result.restitution / material.restitution - 1.0;
      std::printf("%-10s %5.1f  %7.3f  %10.4f  %+6.2f%%  %10.3e  %d\n", name, speed,
                  material.restitution, result.restitution, 100.0 * error, result.contact_time,
                  result.substeps);
      INFO(name << " at " << speed << " m/s: e = " << result.restitution);
      CHECK(std::fabs(error) <= 0.03);
    }
  }
}

TEST_CASE("an elastic impact keeps its energy and lasts the Hertz contact time",
          "[bodies][dem][validation]") {
  for (const char* name : {"steel", "lead"}) {
    io::MaterialRecord material = seed_material(name);
    material.restitution = 1.0;
    for (const double speed : {0.5, 2.0}) {
      const ImpactResult result = impact(material, speed);
      const double expected = hertz_contact_time(material, result.mass, speed);
      std::printf("%s e=1 at %.1f m/s: energy ratio %.5f, contact time %.4e s (Hertz %.4e s)\n",
                  name, speed, result.energy_ratio, result.contact_time, expected);
      CHECK(result.energy_ratio == Approx(1.0).margin(0.01));
      CHECK(result.contact_time == Approx(expected).epsilon(0.05));
    }
  }
}
