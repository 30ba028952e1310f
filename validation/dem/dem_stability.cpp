// The DEM stability map: one normal impact (a sphere of R = 5 dp, dp = 2 mm, at 1 m/s on a wall
// of its own material) per cell of material stiffness x time step x sub-stepping. The time step
// is a multiple of the contact bound b = (3.21/50) (m*/k_n)^{2/5} u_n^{-1/5}
// (physics/dem/hertz_contact.hpp; 1/50 of Hertz's contact time, m* the sphere's mass, k_n of
// the particle contact, u_n the impact speed).
//  * sub-stepping on: the CPU backend with RigidSubstepsMax 200 and the fluid step
//    0.2 h / c0 set to the multiple (through c0); the backend cuts each step into
//    n = ceil(dt / b_n) DEM sub-steps (physics/bodies/body_loads.hpp, dem_substep_plan).
//  * sub-stepping off: the solver never takes a step above the bound (RigidSubstepsMax 1 caps
//    dt at it), so the uncapped step is run outside it, with the solver's own pieces: the
//    particle contact's Hertz force with the calibrated damping (hertz_normal_force, the pair
//    parameters of the scene's body system) on the sphere's lowest particle, and the rigid-body
//    symplectic half and full steps (rigid_body_half_state, rigid_body_full_step) that the
//    backend takes, one contact evaluation per step.
// A cell is stable when the state stays finite, the sphere leaves the wall, the rebound does not
// gain energy (e <= 1.05 e_requested) and the overlap stays below 0.5 dp.
#include <cmath>
#include <cstdio>

#include "dem_impact_scene.hpp"
#include "dem_validation.hpp"
#include "solver/physics/dem/hertz_contact.hpp"

namespace scree::dem_validation {

namespace {

constexpr double kRadius = 0.01;
constexpr int kRadiusCells = 5;
constexpr double kDp = kRadius / kRadiusCells;
constexpr double kSpeed = 1.0;
const double kMultipliers[] = {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0};

// Soft wood to steel: materials/materials.xml, and the soft wood of DualSPHysics'
// Floating_Materials.xml (7e7 Pa, ../shared/reference/dem/hertz_normal_impact.md).
std::vector<io::MaterialRecord> map_materials() {
  const auto make = [](const char* name, double young, double poisson, double restitution,
                       double density) {
    io::MaterialRecord m;
    m.name = name;
    m.young_modulus = young;
    m.poisson_ratio = poisson;
    m.restitution = restitution;
    m.density = density;
    m.kinetic_friction = m.static_friction = 0.5;
    return m;
  };
  return {make("softwood", 7e7, 0.10, 0.50, 450),  make("pvc", 3e9, 0.30, 0.60, 1380),
          make("hardwood", 12e9, 0.20, 0.60, 750), make("limestone", 20e9, 0.25, 0.45, 2500),
          make("granite", 50e9, 0.25, 0.80, 2650), make("steel", 200e9, 0.30, 0.85, 7850)};
}

struct CellOutcome {
  bool finite = true;
  bool left = false;
  double restitution = NAN;
  double penetration = 0.0;  // m
  int substeps = 1;
  double simulated_time = 0.0;
  double time_step = 0.0;
  double substep = 0.0;
};

// The uncapped impact: the sphere as a rigid body whose lowest particle meets the wall.
CellOutcome uncapped_impact(const SphereImpact& impact, const bodies::BodySystem& system,
                            double dt) {
  const ContactPairParameters& pair = system.pairs[0];  // one material, the wall's too
  const RigidBodyInertia& inertia = system.inertia[0];
  const float radius = static_cast<float>(kDp / 4.0);
  RigidBodyState state = system.states[0];
  state.velocity = impact.velocity;
  const double touch_height = state.centre.z - 0.02 * kDp;  // the overlap starts below it
  CellOutcome out;
  out.time_step = dt;
  out.substep = dt;
  bool touched = false;
  const auto load = [&](const RigidBodyState& s) {
    BodyLoad l;
    const double overlap = touch_height - s.centre.z;
    out.penetration = std::max(out.penetration, overlap);
    touched |= overlap > 0.0;
    if (overlap > 0.0)
      l.force.z =
          hertz_normal_force(pair, radius, static_cast<float>(overlap),
                             static_cast<float>(-s.velocity.z), static_cast<float>(inertia.mass));
    return l;
  };
  double time = 0.0;
  while (time < impact.max_time) {
    const RigidBodyState half = rigid_body_half_state(state, inertia, load(state), dt);
    state = rigid_body_full_step(state, half, inertia, load(half), dt);
    time += dt;
    if (!std::isfinite(state.centre.z) || !std::isfinite(state.velocity.z)) {
      out.finite = false;
      break;
    }
    const double overlap = touch_height - state.centre.z;
    out.penetration = std::max(out.penetration, overlap);
    if (touched && overlap <= 0.0 && state.velocity.z > 0.0) {
      out.left = true;
      out.restitution = state.velocity.z / kSpeed;
      break;
    }
  }
  out.simulated_time = time;
  return out;
}

}  // namespace

std::vector<StabilityRun> run_stability_map(const Options& options) {
  std::vector<StabilityRun> runs;
  for (const io::MaterialRecord& material : map_materials()) {
    SphereImpact impact;
    impact.material = material;
    impact.radius = kRadius;
    impact.radius_cells = kRadiusCells;
    impact.velocity = {0.0, 0.0, -kSpeed};
    impact.threads = options.threads;
    const io::CaseData data = sphere_on_wall(impact);
    const bodies::BodySystem system = bodies::make_body_system(data);
    const float bound =
        contact_time_step(system.pairs[0], static_cast<float>(kDp / 4.0), 0.0f,
                          static_cast<float>(kSpeed), static_cast<float>(system.inertia[0].mass));
    // Long enough for 20 elastic contact times: an impact not over by then is stuck.
    impact.max_time = 20.0 * 50.0 * bound;
    for (const bool substeps : {true, false}) {
      for (const double multiplier : kMultipliers) {
        StabilityRun run;
        run.material = material.name;
        run.young_modulus = material.young_modulus;
        run.step_multiplier = multiplier;
        run.substeps = substeps;
        run.restitution_requested = material.restitution;
        const double start = wall_clock();
        const double dt = multiplier * bound;
        CellOutcome out;
        if (substeps) {
          SphereImpact backend = impact;
          backend.substeps_max = 200;
          backend.sound_speed = 0.2 * 1.5 * kDp / dt;  // the fluid step 0.2 h / c0 = dt
          const ImpactOutcome o = run_sphere_impact(backend);
          out.finite = o.finite;
          out.left = o.left;
          out.restitution = o.left ? o.rebound.velocity.z / kSpeed : NAN;
          out.penetration = o.penetration;
          out.substeps = o.substeps;
          out.simulated_time = o.simulated_time;
          out.time_step = o.max_step;
          out.substep = o.min_substep;
        } else {
          out = uncapped_impact(impact, system, dt);
        }
        run.wall_seconds = wall_clock() - start;
        run.bound = bound;
        run.time_step = out.time_step;
        run.substep = out.substep;
        run.substeps_taken = out.substeps;
        run.restitution = out.restitution;
        run.penetration_dp = out.penetration / kDp;
        run.simulated_time = out.simulated_time;
        std::string reason;
        const auto fail = [&](const std::string& why) {
          reason += (reason.empty() ? "" : "; ") + why;
        };
        char text[160];
        if (!out.finite) fail("state not finite");
        if (out.finite && !out.left) fail("did not leave the wall within 20 contact times");
        if (out.left && !(out.restitution <= 1.05 * material.restitution)) {
          std::snprintf(text, sizeof text, "energy gained: e = %.3f > 1.05 e_requested",
                        out.restitution);
          fail(text);
        }
        if (!(run.penetration_dp <= 0.5)) {
          std::snprintf(text, sizeof text, "overlap %.3f dp > 0.5 dp", run.penetration_dp);
          fail(text);
        }
        run.stable = reason.empty();
        // A stable cell may still be inaccurate: say so past 5 % of e.
        const double e_error = out.restitution / material.restitution - 1.0;
        if (reason.empty() && std::fabs(e_error) > 0.05) {
          std::snprintf(text, sizeof text, "ok, but e %+.1f %% off", 100.0 * e_error);
          reason = text;
        }
        run.reason = reason.empty() ? "ok" : reason;
        runs.push_back(run);
      }
    }
  }
  return runs;
}

}  // namespace scree::dem_validation
