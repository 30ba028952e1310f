// Bodies and periodic boundaries: a sphere crossing the periodic x boundary keeps its shape (its
// particles wrapped one by one, its centre wrapped), and two spheres collide across the boundary
// (the contact search sees through it), exchanging momentum as an equal-mass elastic pair does.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem_scene.hpp"
#include "solver/physics/particle_kind.hpp"

using namespace scree;
using namespace scree::testing;

namespace {

constexpr double kDp = 0.002;
constexpr double kRadius = 4 * kDp;
constexpr double kLength = 0.06;  // periodic x: [0, kLength)

DemSceneBuilder periodic_scene() {
  DemSceneBuilder scene(kDp, {-0.5 * kDp, -0.02, -0.02}, {kLength - 0.5 * kDp, 0.02, 0.02});
  scene.parameters().periodic = {true, false, false};
  io::MaterialRecord steel = seed_material("steel", 0.0);
  steel.restitution = 1.0;
  scene.materials().materials = {steel};
  scene.materials().wall_material = "steel";
  return scene;
}

void add_sphere(DemSceneBuilder& scene, const Vector3d& centre) {
  const Vector3d extent{kRadius, kRadius, kRadius};
  scene.add_body({centre - extent, centre + extent}, "steel", 7850.0,
                 [&](const Vector3d& p) { return norm(p - centre) <= kRadius + 1e-9; });
}

double minimum_image(double d) {
  return d - kLength * std::round(d / kLength);
}

}  // namespace

TEST_CASE("a body crosses a periodic boundary whole", "[bodies][periodic]") {
  DemSceneBuilder scene = periodic_scene();
  add_sphere(scene, {kLength - 6 * kDp, 0.0, 0.0});
  SceneRun run(scene.build());
  run.set_body_velocity(0, {2.0, 0.0, 0.0}, {0.0, 0.0, 50.0});
  while (run.time() < 0.01) run.step();  // 2 cm: across the boundary
  const RigidBodyState& body = run.bodies().states[0];
  CHECK(body.centre.x >= 0.0);
  CHECK(body.centre.x < kLength);
  CHECK(body.centre.x < 0.02);  // wrapped to the start of the period
  const ParticleState particles = run.particles();
  const bodies::BodySystem& system = run.bodies();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particle_type(particles.kind[i]) != ParticleType::body) continue;
    CHECK(particles.position[i].x >= -0.5 * kDp);
    CHECK(particles.position[i].x < kLength - 0.5 * kDp);
    const std::uint32_t member = particles.id[i] - system.first_member_id;
    const Vector3d arm = rotate(body.orientation, to_double(system.member_offsets[member]));
    CHECK(minimum_image(particles.position[i].x - body.centre.x - arm.x) ==
          Approx(0.0).margin(1e-9));
    CHECK(particles.position[i].z - body.centre.z - arm.z == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("two bodies collide across a periodic boundary", "[bodies][periodic][dem]") {
  DemSceneBuilder scene = periodic_scene();
  add_sphere(scene, {kLength - 5 * kDp, 0.0, 0.0});  // moving +x towards the boundary
  add_sphere(scene, {4 * kDp, 0.0, 0.0});            // at rest just past it
  SceneRun run(scene.build());
  run.set_body_velocity(0, {1.0, 0.0, 0.0});
  bool touched = false;
  while (run.time() < 0.02) {
    run.step();
    const bool touching = run.bodies().contact_weight[0] > 0.0f;
    touched |= touching;
    if (touched && !touching) break;
  }
  REQUIRE(touched);
  // Equal masses, central, elastic: the velocities swap.
  CHECK(run.bodies().states[0].velocity.x == Approx(0.0).margin(0.01));
  CHECK(run.bodies().states[1].velocity.x == Approx(1.0).epsilon(0.01));
}
