// Normal impacts of particle spheres on a particle wall:
//  * dem_restitution: steel, aluminium and lead (the seed's table) at 0.1 .. 5 m/s; the damping
//    c(e) of the Hertz contact is calibrated so that e is the requested one at every speed
//    (Kuwabara & Kono 1987 damping form, ../shared/reference/dem/hertz_normal_impact.md);
//  * dem_contact_time: e = 1, the duration of the contact against Hertz's closed form and the
//    kinetic energy kept.
// Resolutions: the sphere of radius 10 mm made of R = 3, 5, 8 dp.
#include <cmath>
#include <cstdio>

#include "dem_impact_scene.hpp"
#include "dem_validation.hpp"

namespace scree::dem_validation {

using testing::DemSceneBuilder;
using testing::SceneRun;

io::MaterialRecord alumina_material() {
  io::MaterialRecord material;
  material.name = "alumina";
  material.young_modulus = 380e9;
  material.poisson_ratio = 0.23;
  material.restitution = 0.98;
  material.density = 4000;
  material.kinetic_friction = 0.092;
  material.static_friction = 0.092;
  return material;
}

io::CaseData sphere_on_wall(const SphereImpact& impact) {
  const double dp = impact.radius / impact.radius_cells;
  const double radius = impact.radius_cells * dp;
  const double half = radius + 10 * dp;
  DemSceneBuilder scene(dp, {-half, -half, -5 * dp}, {half, half, 2 * radius + 12 * dp});
  io::CaseParameters& p = scene.parameters();
  p.rigid_substeps_max = impact.substeps_max;
  p.speed_of_sound = impact.sound_speed;
  p.eos_b = p.speed_of_sound * p.speed_of_sound * p.reference_density / p.gamma;
  p.time_max = impact.max_time;
  scene.materials().materials = {impact.material};
  scene.materials().wall_material = impact.material.name;
  const double wall = radius + 5 * dp;
  scene.add_wall({{-wall, -wall, -dp}, {wall, wall, 0.0}});  // two layers, top at z = 0
  // The lowest particle 0.02 dp from touching the wall's top layer (contact at dp).
  const Vector3d centre{0.0, 0.0, radius + dp};
  scene.add_body(
      {centre - Vector3d{radius, radius, radius}, centre + Vector3d{radius, radius, radius}},
      impact.material.name, impact.material.density,
      [&](const Vector3d& point) { return norm(point - centre) <= radius + 1e-9 * dp; },
      {0.0, 0.0, 0.02 * dp});
  return scene.build();
}

ImpactOutcome run_sphere_impact(const SphereImpact& impact) {
  const double dp = impact.radius / impact.radius_cells;
  const io::CaseData data = sphere_on_wall(impact);
  SceneRun run(data, impact.threads);
  run.set_body_velocity(0, impact.velocity);
  ImpactOutcome out;
  out.particles = data.parameters.fluid_count + data.parameters.boundary_count;
  out.inertia = run.bodies().inertia[0];
  out.lever_arm = impact.radius_cells * dp;
  const double speed = -impact.velocity.z;
  // The overlap is sampled at the ends of the (fluid) steps. Contact starts at t = 0.02 dp / v and
  // ends when the centre is back at the touching height (interpolated in the free flight after the
  // rebound), so the duration does not depend on the step size.
  const double touch_time = 0.02 * dp / speed;
  const double touch_height = run.bodies().states[0].centre.z - 0.02 * dp;
  bool touched = false;
  while (run.time() < impact.max_time) {
    const StepReport report = run.step();
    if (out.steps == 0) out.first_step = report.time_step;
    out.max_step = std::max(out.max_step, report.time_step);
    out.substeps = std::max(out.substeps, report.dem_substeps);
    const double substep = report.time_step / std::max(1, report.dem_substeps);
    out.min_substep = out.steps == 0 ? substep : std::min(out.min_substep, substep);
    ++out.steps;
    const bodies::BodySystem& system = run.bodies();
    const RigidBodyState& s = system.states[0];
    if (!std::isfinite(s.centre.z) || !std::isfinite(s.velocity.z)) {
      out.finite = false;
      break;
    }
    out.penetration = std::max(out.penetration, touch_height - s.centre.z);
    // A contact can begin and end inside one step of DEM sub-steps: the rebound (upward
    // velocity) tells it happened.
    const bool touching = system.contact_weight[0] > 0.0f;
    touched |= touching || s.velocity.z > 0.0;
    if (touched && !touching && s.velocity.z > 0.0) {
      out.left = true;
      out.rebound = s;
      out.contact_time = run.time() - (s.centre.z - touch_height) / s.velocity.z - touch_time;
      break;
    }
  }
  out.simulated_time = run.time();
  if (!out.left) out.rebound = run.bodies().states[0];
  return out;
}

double hertz_contact_time(const io::MaterialRecord& material, double mass, double dp,
                          double speed) {
  const double modulus = 1.0 / (2.0 * (1.0 - material.poisson_ratio * material.poisson_ratio) /
                                material.young_modulus);
  const double radius = dp / 4.0;
  return 2.868 * std::pow(mass * mass / (radius * modulus * modulus * speed), 0.2);
}

namespace {

constexpr double kRadius = 0.01;
const int kRadiusCells[] = {3, 5, 8};

ResultRecord impact_record(const std::string& name, const std::string& title,
                           const std::string& reference, int index) {
  ResultRecord record;
  record.case_name = name;
  record.title = title;
  record.reference = reference;
  record.resolution = "R=" + std::to_string(kRadiusCells[index]) + "dp";
  record.resolution_index = index;
  record.dp = kRadius / kRadiusCells[index];
  return record;
}

}  // namespace

std::vector<ResultRecord> run_restitution(const Options& options) {
  std::vector<ResultRecord> records;
  for (int index = 0; index < 3; ++index) {
    if (!options.runs_resolution(index)) continue;
    ResultRecord record = impact_record(
        "dem_restitution",
        "Normal impact restitution of particle spheres (steel, aluminium, lead; 0.1-5 m/s)",
        "the requested e of the seed's table (steel 0.85, aluminium 0.75, lead 0.40) through the "
        "calibrated Hertz damping; closed forms in ../shared/reference/dem/hertz_normal_impact.md",
        index);
    const double start = wall_clock();
    double worst = 0.0;
    for (const char* name : {"steel", "aluminium", "lead"}) {
      const io::MaterialRecord material = testing::seed_material(name);
      double material_worst = 0.0;
      for (const double speed : {0.1, 0.5, 1.0, 2.0, 5.0}) {
        SphereImpact impact;
        impact.material = material;
        impact.radius = kRadius;
        impact.radius_cells = kRadiusCells[index];
        impact.velocity = {0.0, 0.0, -speed};
        impact.threads = options.threads;
        const ImpactOutcome out = run_sphere_impact(impact);
        record.particles = out.particles;
        record.steps += out.steps;
        const double e = out.left ? out.rebound.velocity.z / speed : NAN;
        const double error = std::fabs(e - material.restitution) / material.restitution;
        material_worst = std::isfinite(error) ? std::max(material_worst, error) : INFINITY;
        std::printf("  dem_restitution %s %-9s v %4.1f m/s: e %.4f (asked %.2f, %+.2f %%)\n",
                    record.resolution.c_str(), name, speed, e, material.restitution,
                    100.0 * (e / material.restitution - 1.0));
      }
      record.add(std::string("restitution_error_") + name, material_worst, 0.02, "",
                 std::string("max |e - e_requested| / e_requested of ") + name +
                     " at 0.1, 0.5, 1, 2, 5 m/s");
      worst = std::max(worst, material_worst);
    }
    record.add("restitution_error_max", worst, 0.02, "",
               "max |e - e_requested| / e_requested over steel, aluminium, lead at 0.1-5 m/s");
    record.headline = "restitution_error_max";
    record.wall_seconds = wall_clock() - start;
    record.finish();
    records.push_back(record);
  }
  return records;
}

std::vector<ResultRecord> run_contact_time(const Options& options) {
  std::vector<ResultRecord> records;
  for (int index = 0; index < 3; ++index) {
    if (!options.runs_resolution(index)) continue;
    ResultRecord record = impact_record(
        "dem_contact_time", "Elastic (e = 1) Hertz contact time and kinetic energy kept",
        "Hertz contact time of the particle-level contact, t_c = 2.868 (m*^2 / (R* E*^2 "
        "v))^(1/5) with R* = dp/4 (Johnson 1985, ch. 11; "
        "../shared/reference/dem/hertz_normal_impact.md)",
        index);
    const double start = wall_clock();
    double time_worst = 0.0, energy_worst = 0.0;
    for (const char* name : {"steel", "lead"}) {
      io::MaterialRecord material = testing::seed_material(name);
      material.restitution = 1.0;
      for (const double speed : {0.5, 2.0}) {
        SphereImpact impact;
        impact.material = material;
        impact.radius = kRadius;
        impact.radius_cells = kRadiusCells[index];
        impact.velocity = {0.0, 0.0, -speed};
        impact.threads = options.threads;
        const ImpactOutcome out = run_sphere_impact(impact);
        record.particles = out.particles;
        record.steps += out.steps;
        const double expected = hertz_contact_time(material, out.inertia.mass, record.dp, speed);
        const double time_error =
            out.left ? std::fabs(out.contact_time / expected - 1.0) : INFINITY;
        const double energy_error =
            out.left ? std::fabs(squared_norm(out.rebound.velocity) / (speed * speed) - 1.0)
                     : INFINITY;
        time_worst = std::max(time_worst, time_error);
        energy_worst = std::max(energy_worst, energy_error);
        std::printf("  dem_contact_time %s %-5s v %.1f m/s: t_c %.4e s (Hertz %.4e s, %+.3f %%)\n",
                    record.resolution.c_str(), name, speed, out.contact_time, expected,
                    100.0 * (out.contact_time / expected - 1.0));
      }
    }
    record.add("contact_time_error", time_worst, 0.02, "",
               "max |t_c / t_Hertz - 1|, steel and lead at 0.5 and 2 m/s, e = 1; "
               "t_Hertz = 2.868 (m*^2 / (R* E*^2 v))^(1/5), R* = dp/4");
    record.add("energy_error", energy_worst, 0.01, "",
               "max |E_rebound / E_impact - 1| of the same elastic impacts");
    record.headline = "contact_time_error";
    record.wall_seconds = wall_clock() - start;
    record.finish();
    records.push_back(record);
  }
  return records;
}

}  // namespace scree::dem_validation
