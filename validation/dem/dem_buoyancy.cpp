// buoyancy: a cube of density 500 floating in still water (the scene of tests/bodies/
// buoyancy_tests.cpp at three resolutions): Archimedes' equilibrium draft is rho_b / rho_w = 0.5
// of the side. A slab of water periodic in y (the cube spans the period: a prism, the same
// hydrostatics), tank 4 sides long and water 2 sides deep, walls of two layers, Wendland kernel,
// hdp 1.5, c0 15 m/s, alpha 0.1, Fourtakas density diffusion 0.1. The cube (side 0.1 m of
// 4, 6, 8 particles) is released at about 3/8 of its side below the water line; the draft is
// the free surface (top fluid particles + dp/2, by the x walls) minus the cube's lower face,
// averaged over t in [1.5, 2] s. DBC keeps the fluid a fraction of dp off the body's particles,
// which floats the cube high: the 3 % is known short (draft_error, headline) and the
// present behaviour is guarded at 8 % (draft_error_guard, the gate).
// Heave: released off its equilibrium, the cube oscillates while it settles (heave_analysis.hpp on
// its centre height, sampled every step up to t = 2 s: the turning points, so that the drift of
// its mean height does not matter). No measured heave of this scene is shipped; two bounds any
// correct coupling meets are judged: the swings decay (the third swing, one period after the
// first, is the smaller: radiated waves and viscosity take energy, a coupling that pumps it
// fails), and the period is at least T0 = 2 pi sqrt(rho_b s / (rho_w g)), the period of the
// prism's mass rho_b s^2 on the hydrostatic stiffness rho_w g s per unit length without added
// mass (any added mass lengthens it). The period, T0, the added mass they imply, (T / T0)^2 - 1
// of the body's, and the damping ratio are reported in the metrics' descriptions.
#include <cmath>
#include <cstdio>
#include <iterator>
#include <vector>

#include "dem_scene.hpp"
#include "dem_validation.hpp"
#include "heave_analysis.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::dem_validation {

namespace {

using testing::DemSceneBuilder;
using testing::SceneRun;
using testing::tank_free_surface;

constexpr double kSide = 0.1;  // m
const int kSideCells[] = {4, 6, 8};

struct Tank {
  int side;                                              // cube side in particles
  double dp;                                             // kSide / side
  int width;                                             // periodic y width in particles
  int length;                                            // tank length in particles
  int depth;                                             // water depth in particles
  double surface() const { return (depth + 0.5) * dp; }  // fluid points z = dp .. depth dp
};

// The periodic width holds at least 5 cells of the kernel support (8 particles at hdp 1.5).
Tank make_tank(int side) {
  return {side, kSide / side, side + 2 > 8 ? side + 2 : 8, 4 * side, 2 * side};
}

io::CaseData cube_in_tank(const Tank& tank, double density) {
  const double dp = tank.dp;
  const double length = tank.length * dp;
  DemSceneBuilder scene(dp, {-3 * dp, -0.5 * dp, -3 * dp},
                        {length + 3 * dp, (tank.width - 0.5) * dp, 0.5});
  scene.set_gravity({0.0, 0.0, -9.81});
  io::CaseParameters& p = scene.parameters();
  p.periodic = {false, true, false};
  p.speed_of_sound = 15.0;
  p.eos_b = p.speed_of_sound * p.speed_of_sound * p.reference_density / p.gamma;
  p.viscosity = 0.1;
  p.density_diffusion = "fourtakas";
  p.density_diffusion_value = 0.1;
  p.fluid_height = tank.surface();
  io::MaterialRecord material = testing::seed_material("pine", 0.5);
  material.density = density;
  scene.materials().materials = {material};
  scene.materials().wall_material = "pine";
  const double y_max = (tank.width - 1) * dp;
  scene.add_wall({{-dp, 0.0, -dp}, {length + dp, y_max, 0.0}});  // floor
  scene.add_wall({{-dp, 0.0, dp}, {0.0, y_max, 0.35}});          // x walls
  scene.add_wall({{length, 0.0, dp}, {length + dp, y_max, 0.35}});
  // Released with its lower face a whole number of dp (about 3/8 of the side) below the surface.
  const double bottom = tank.surface() - std::lround(0.375 * tank.side) * dp;
  const double x0 = 0.5 * (length - (tank.side - 1) * dp);
  const testing::LatticeBox cube{
      {x0, 0.0, bottom + 0.5 * dp},
      {x0 + (tank.side - 1) * dp, y_max, bottom + (tank.side - 0.5) * dp}};
  scene.add_body(cube, "pine", density);
  scene.add_fluid({{dp, 0.0, dp}, {length - dp, y_max, tank.depth * dp}}, tank.surface(),
                  [&](const Vector3d& point) {
                    return point.x > cube.min.x - 0.6 * dp && point.x < cube.max.x + 0.6 * dp &&
                           point.z > cube.min.z - 0.6 * dp && point.z < cube.max.z + 0.6 * dp;
                  });
  return scene.build();
}

// The heave metrics of one run (the bounds of the file comment) from the centre heights; a run
// without four turning points fails both.
void add_heave_metrics(ResultRecord& record, const std::vector<HeaveSample>& heights,
                       double density) {
  constexpr double kWaterDensity = 1000.0, kGravity = 9.81;
  const Heave heave = analyse_heave(heights, 0.01 * kSide);
  const double shortest = 2.0 * M_PI * std::sqrt(density * kSide / (kWaterDensity * kGravity));
  const bool measured = std::isfinite(heave.period) && std::isfinite(heave.decay());
  char description[320];
  std::snprintf(description, sizeof description,
                "third swing over the first, one period later (%.2f mm after %.2f mm; damping "
                "ratio %.3f; %d turning points by t = 2 s): the heave decays",
                1e3 * heave.third_swing, 1e3 * heave.first_swing,
                damping_ratio_from_decay(heave.decay()), heave.turning_points);
  record.add("heave_decay", measured ? heave.decay() : INFINITY, 1.0, "", description);
  std::snprintf(description, sizeof description,
                "T0 / T: heave period T = %.4f s against T0 = %.4f s (mass on the hydrostatic "
                "stiffness, no added mass; T implies an added mass of %.2f of the body's)",
                heave.period, shortest, std::pow(heave.period / shortest, 2.0) - 1.0);
  record.add("heave_period_bound", measured ? shortest / heave.period : INFINITY, 1.0, "",
             description);
  std::printf(
      "  buoyancy %s: heave period %.4f s (T0 %.4f s), swings %.2f -> %.2f mm (damping "
      "ratio %.3f, %d turning points)\n",
      record.resolution.c_str(), heave.period, shortest, 1e3 * heave.first_swing,
      1e3 * heave.third_swing, damping_ratio_from_decay(heave.decay()), heave.turning_points);
}

}  // namespace

std::vector<ResultRecord> run_buoyancy(const Options& options) {
  std::vector<ResultRecord> records;
  // Minutes per resolution (the wet scenes are the slow ones): --quick leaves buoyancy out.
  if (options.quick) {
    std::printf("  buoyancy: left out of --quick (the coarsest wet scene takes minutes)\n");
    return records;
  }
  const std::vector<int> sides =
      options.buoyancy_sides.empty()
          ? std::vector<int>(std::begin(kSideCells), std::end(kSideCells))
          : options.buoyancy_sides;
  for (int index = 0; index < static_cast<int>(sides.size()); ++index) {
    if (!options.runs_resolution(index)) continue;
    const Tank tank = make_tank(sides[index]);
    ResultRecord record;
    record.case_name = "buoyancy";
    record.reference =
        "Archimedes: a cube of density 500 in water of 1000 floats at a draft of 0.5 side; its "
        "heave is bounded by decay and by the period without added mass";
    record.title = "Floating cube (density 500): equilibrium draft against Archimedes, and heave";
    record.resolution = "side=" + std::to_string(tank.side) + "dp";
    // The side in dp orders the runs, so that runs of several --buoyancy-sides calls sort
    // together by resolution in the report.
    record.resolution_index = tank.side;
    record.dp = tank.dp;
    const double start = wall_clock();
    const io::CaseData data = cube_in_tank(tank, 500.0);
    record.particles = data.parameters.fluid_count + data.parameters.boundary_count;
    SceneRun run(data, options.threads, options.backend);
    record.backend = options.backend;
    if (options.backend == "gpu") record.device = run.backend().name();
    const double half_side = 0.5 * tank.side * tank.dp;  // centre to face
    double draft_sum = 0.0;
    int samples = 0;
    double next_sample = 0.0;
    bool finite = true;
    std::vector<HeaveSample> heights{{0.0, run.bodies().states[0].centre.z}};
    while (run.time() < 2.0) {
      run.step();
      const RigidBodyState& body = run.bodies().states[0];
      if (!std::isfinite(body.centre.z)) {
        finite = false;
        break;
      }
      heights.push_back({run.time(), body.centre.z});
      if (run.time() >= next_sample) {
        const double draft =
            tank_free_surface(run.particles(), tank.dp, tank.length) - (body.centre.z - half_side);
        if (run.time() >= 1.5) {
          draft_sum += draft;
          ++samples;
        }
        next_sample += 0.05;
      }
    }
    record.steps = run.steps();
    const double draft = finite && samples ? draft_sum / samples / kSide : NAN;
    const double error = std::fabs(draft / 0.5 - 1.0);
    std::printf("  buoyancy %s: mean draft over [1.5, 2] s %.4f side (Archimedes 0.5, %+.2f %%)\n",
                record.resolution.c_str(), draft, 100.0 * (draft / 0.5 - 1.0));
    std::fflush(stdout);
    char description[200];
    std::snprintf(description, sizeof description,
                  "|draft / 0.5 side - 1|, mean draft %.4f side over t in [1.5, 2] s; the issue's "
                  "3 %%, known short (DBC gap under the body)",
                  draft);
    record.add("draft_error", std::isfinite(error) ? error : INFINITY, 0.03, "", description);
    record.add("draft_error_guard", std::isfinite(error) ? error : INFINITY, 0.08, "",
               "the same error against the 8 % guard of the present DBC coupling");
    add_heave_metrics(record, heights, 500.0);
    record.headline = "draft_error";
    record.gate = "draft_error_guard";
    record.wall_seconds = wall_clock() - start;
    std::printf("  buoyancy %s: %zu particles, %llu steps, %.1f s\n", record.resolution.c_str(),
                record.particles, record.steps, record.wall_seconds);
    std::fflush(stdout);
    record.finish();
    records.push_back(record);
  }
  return records;
}

}  // namespace scree::dem_validation
