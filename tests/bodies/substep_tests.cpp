// DEM sub-stepping (solver/bodies/README.md): inside one fluid step the bodies and contacts take
// n steps of dt / n, the fluid's load held at its half-step value. Shown here to converge to the
// un-sub-stepped answer (RigidSubstepsMax = 1: the contact time step bounds every step): an
// oblique impact with friction (normal and tangential springs, sliding, spin) comes out the same
// whether the fluid step holds 1, ~10 or ~40 contact steps. Also: a cube landing flat, with 25
// particle pairs touching at once, still gives the requested restitution (the mass per contact).
// And run.json counts the sub-steps (what a debris scene's step costs beyond the fluid), across a
// restart too.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>

#include "dem_scene.hpp"
#include "solver/app/simulation_run.hpp"
#include "solver/io/atomic_file.hpp"

using namespace scree;
using namespace scree::testing;

namespace {

constexpr double kDp = 0.002;

struct Rebound {
  RigidBodyState state;
  int substeps = 0;
  std::uint64_t steps = 0;
};

// A sphere (R = 5 dp) hitting the wall at 45 degrees, 1 m/s each way, mu = 0.3; the sound speed
// sets the fluid step (dt = 0.2 h / c0) and so the number of sub-steps.
Rebound oblique_impact(int substeps_max, double sound_speed) {
  const double radius = 5 * kDp;
  DemSceneBuilder scene(kDp, {-0.03, -0.03, -0.01}, {0.05, 0.03, 0.05});
  scene.parameters().rigid_substeps_max = substeps_max;
  scene.parameters().speed_of_sound = sound_speed;
  scene.parameters().eos_b = sound_speed * sound_speed * 1000.0 / 7.0;
  const io::MaterialRecord steel = seed_material("steel", 0.3);
  scene.materials().materials = {steel};
  scene.materials().wall_material = "steel";
  scene.add_wall({{-0.025, -0.025, -kDp}, {0.045, 0.025, 0.0}});
  const Vector3d centre{0.0, 0.0, radius + kDp};
  scene.add_body(
      {centre - Vector3d{radius, radius, radius}, centre + Vector3d{radius, radius, radius}},
      "steel", steel.density, [&](const Vector3d& p) { return norm(p - centre) <= radius + 1e-9; },
      {0.0, 0.0, 0.02 * kDp});
  SceneRun run(scene.build());
  run.set_body_velocity(0, {1.0, 0.0, -1.0});
  Rebound result;
  bool touched = false;
  while (run.time() < 0.01) {
    const StepReport report = run.step();
    result.substeps = std::max(result.substeps, report.dem_substeps);
    const bool touching = run.bodies().contact_weight[0] > 0.0f;
    touched |= touching;
    if (touched && !touching) break;
  }
  result.state = run.bodies().states[0];
  result.steps = run.steps();
  return result;
}

}  // namespace

TEST_CASE("DEM sub-steps converge to the un-sub-stepped answer", "[bodies][dem][validation]") {
  const Rebound reference = oblique_impact(1, 10.0);
  std::printf("substeps  steps  vx        vz        wy        (reference: RigidSubstepsMax 1)\n");
  std::printf("%8d %6llu  %.6f  %.6f  %.4f\n", reference.substeps,
              static_cast<unsigned long long>(reference.steps), reference.state.velocity.x,
              reference.state.velocity.z, reference.state.angular_velocity.y);
  CHECK(reference.substeps == 1);
  CHECK(reference.state.velocity.z > 0.5);           // it bounced
  CHECK(reference.state.angular_velocity.y > 10.0);  // friction spun it (forward roll)
  for (const double sound_speed : {10.0, 2.5}) {
    const Rebound run = oblique_impact(200, sound_speed);
    std::printf("%8d %6llu  %.6f  %.6f  %.4f\n", run.substeps,
                static_cast<unsigned long long>(run.steps), run.state.velocity.x,
                run.state.velocity.z, run.state.angular_velocity.y);
    CHECK(run.substeps > 5);
    CHECK(run.state.velocity.x == Approx(reference.state.velocity.x).epsilon(0.005));
    CHECK(run.state.velocity.z == Approx(reference.state.velocity.z).epsilon(0.005));
    CHECK(run.state.angular_velocity.y ==
          Approx(reference.state.angular_velocity.y).epsilon(0.005));
  }
}

TEST_CASE("a cube landing flat on 25 particle pairs rebounds with the requested restitution",
          "[bodies][dem][validation]") {
  for (const char* name : {"steel", "lead"}) {
    DemSceneBuilder scene(kDp, {-0.03, -0.03, -0.01}, {0.03, 0.03, 0.05});
    const io::MaterialRecord material = seed_material(name);
    scene.materials().materials = {material};
    scene.materials().wall_material = name;
    scene.add_wall({{-0.02, -0.02, -kDp}, {0.02, 0.02, 0.0}});
    scene.add_body({{-2 * kDp, -2 * kDp, kDp}, {2 * kDp, 2 * kDp, 5 * kDp}}, name, material.density,
                   {}, {0.0, 0.0, 0.02 * kDp});
    SceneRun run(scene.build());
    run.set_body_velocity(0, {0.0, 0.0, -1.0});
    bool touched = false;
    float most_pairs = 0.0f;
    while (run.time() < 0.01) {
      run.step();
      const float pairs = run.bodies().contact_weight[0];
      most_pairs = std::max(most_pairs, pairs);
      touched |= pairs > 0.0f;
      if (touched && pairs == 0.0f) break;
    }
    const double restitution = run.bodies().states[0].velocity.z / 1.0;
    std::printf("%s cube flat at 1 m/s: %.0f pairs, e = %.4f (asked %.2f, %+.2f %%)\n", name,
                most_pairs, restitution, material.restitution,
                100.0 * (restitution / material.restitution - 1.0));
    CHECK(most_pairs == Approx(25.0f));
    CHECK(restitution == Approx(material.restitution).epsilon(0.03));
  }
}

namespace {

struct SubstepCount {
  std::uint64_t steps = 0, total = 0, maximum = 0;
};

// run_simulation on a case folder to `time_max` (continuing the folder's run when `restart`),
// then the step and sub-step counts of its run.json.
SubstepCount run_case(const std::string& case_directory, const std::string& output, double time_max,
                      bool restart) {
  RunOptions options;
  options.case_directory = case_directory;
  options.output_directory = output;
  options.threads = 1;
  options.time_max = time_max;
  options.restart = restart;
  options.quiet = true;
  std::ostringstream log;
  const RunResult result = run_simulation(options, log);
  INFO(log.str());
  REQUIRE(result.exit_code == 0);
  const std::string json = io::read_whole_file(output + "/run.json");
  std::smatch match;
  REQUIRE(std::regex_search(json, match, std::regex(R"("steps": ([0-9]+))")));
  SubstepCount count;
  count.steps = std::stoull(match[1]);
  REQUIRE(std::regex_search(
      json, match,
      std::regex(
          R"("dem_substeps": \{"total": ([0-9]+), "mean": ([0-9.e+-]+), "max": ([0-9]+)\})")));
  count.total = std::stoull(match[1]);
  count.maximum = std::stoull(match[3]);
  CHECK(std::stod(match[2]) ==
        Approx(static_cast<double>(count.total) / static_cast<double>(count.steps)));
  return count;
}

}  // namespace

TEST_CASE("run.json counts the DEM sub-steps and keeps the count across a restart",
          "[bodies][dem]") {
  namespace fs = std::filesystem;
  // A steel sphere (R = 5 dp) dropped 1 dp above a steel wall at a low sound speed: a long fluid
  // step, so the contacts are sub-stepped.
  const double radius = 5 * kDp;
  DemSceneBuilder scene(kDp, {-0.03, -0.03, -0.01}, {0.03, 0.03, 0.05});
  scene.set_gravity({0.0, 0.0, -9.81});
  scene.parameters().rigid_substeps_max = 200;
  scene.parameters().speed_of_sound = 10.0;
  scene.parameters().eos_b = 10.0 * 10.0 * 1000.0 / 7.0;
  scene.parameters().time_out = 0.01;
  const io::MaterialRecord steel = seed_material("steel", 0.3);
  scene.materials().materials = {steel};
  scene.materials().wall_material = "steel";
  scene.add_wall({{-0.02, -0.02, -kDp}, {0.02, 0.02, 0.0}});
  const Vector3d centre{0.0, 0.0, radius + 2 * kDp};
  scene.add_body(
      {centre - Vector3d{radius, radius, radius}, centre + Vector3d{radius, radius, radius}},
      "steel", steel.density, [&](const Vector3d& p) { return norm(p - centre) <= radius + 1e-9; });
  const io::CaseData data = scene.build();
  const fs::path folder = fs::temp_directory_path() / "scree_substep_count_test";
  fs::remove_all(folder);
  fs::create_directories(folder);
  io::write_case_directory((folder / "case").string(), data);

  const SubstepCount whole =
      run_case((folder / "case").string(), (folder / "whole").string(), 0.03, false);
  // The same steps one at a time, on the case as read back: the sum and the largest of
  // StepReport::dem_substeps.
  SceneRun run(io::read_case_directory((folder / "case").string()));
  SubstepCount stepped;
  while (stepped.steps < whole.steps) {
    const StepReport report = run.step();
    ++stepped.steps;
    stepped.total += static_cast<std::uint64_t>(report.dem_substeps);
    stepped.maximum = std::max(stepped.maximum, static_cast<std::uint64_t>(report.dem_substeps));
  }
  std::printf("%llu steps, %llu DEM sub-steps (at most %llu in one step)\n",
              static_cast<unsigned long long>(whole.steps),
              static_cast<unsigned long long>(whole.total),
              static_cast<unsigned long long>(whole.maximum));
  CHECK(whole.total == stepped.total);
  CHECK(whole.maximum == stepped.maximum);
  CHECK(whole.maximum > 1);  // the contact was sub-stepped
  CHECK(whole.total > whole.steps);

  // Stopped at 0.015 s and continued to 0.03 s: the counts of the uninterrupted run.
  run_case((folder / "case").string(), (folder / "split").string(), 0.015, false);
  const SubstepCount split =
      run_case((folder / "case").string(), (folder / "split").string(), 0.03, true);
  CHECK(split.steps == whole.steps);
  CHECK(split.total == whole.total);
  CHECK(split.maximum == whole.maximum);
  fs::remove_all(folder);
}
