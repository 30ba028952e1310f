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
#include <cmath>
#include <cstdio>
#include <iterator>
#include <vector>

#include "dem_scene.hpp"
#include "dem_validation.hpp"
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
        "Archimedes: a cube of density 500 in water of 1000 floats at a draft of 0.5 side";
    record.title = "Floating cube (density 500): equilibrium draft against Archimedes";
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
    while (run.time() < 2.0) {
      run.step();
      const RigidBodyState& body = run.bodies().states[0];
      if (!std::isfinite(body.centre.z)) {
        finite = false;
        break;
      }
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
