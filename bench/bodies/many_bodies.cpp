// Many rigid bodies on the CPU (issue 6: no fixed limit on the number of bodies; DualSPHysics stops
// at 2,047). A dry scene built in memory: an N x N x L array of granite cubes of 2 x 2 x 2
// particles (dp = 0.01 m, 1 dp apart) dropped 0.5 dp onto a granite floor of 2 particle layers,
// gravity on. Prints the setup time, each step's wall time, DEM sub-steps and dropped contact
// records, the bodies' lowest centre and the peak resident memory. Never run by ctest.
// Usage: many_bodies [N (100)] [L (10)] [steps (3)] [threads (all)]
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "dem_scene.hpp"

using namespace scree;
using namespace scree::testing;

int main(int argc, char** argv) {
  const int side = argc > 1 ? std::atoi(argv[1]) : 100;
  const int layers = argc > 2 ? std::atoi(argv[2]) : 10;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 3;
  const int threads = argc > 4 ? std::atoi(argv[4]) : omp_get_max_threads();
  if (side < 1 || layers < 1 || steps < 1 || threads < 1) {
    std::fprintf(stderr, "usage: many_bodies [N >= 1] [L >= 1] [steps >= 1] [threads >= 1]\n");
    return 1;
  }
  const double dp = 0.01;
  const double pitch = 3.0 * dp;  // a cube is 2 dp across: 1 dp of gap
  const auto clock = [] { return std::chrono::steady_clock::now(); };
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };

  const auto setup_start = clock();
  const double extent = side * pitch + 2 * dp;
  DemSceneBuilder scene(dp, {-4 * dp, -4 * dp, -4 * dp},
                        {extent + 4 * dp, extent + 4 * dp, layers * pitch + 6 * dp});
  scene.set_gravity({0.0, 0.0, -9.81});
  scene.materials().materials = {seed_material("granite")};
  scene.materials().wall_material = "granite";
  scene.add_wall({{-2 * dp, -2 * dp, -dp}, {extent, extent, 0.0}});
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) {
        // Lattice-aligned cubes whose bottom is 1.5 dp above the floor's top (0.5 dp to fall).
        const Vector3d corner{i * pitch, j * pitch, 1.0 * dp + k * pitch};
        scene.add_body({corner, corner + Vector3d{dp, dp, dp}}, "granite", 2650.0, {},
                       {0.0, 0.0, 0.5 * dp});
      }
  SceneRun run(scene.build(), threads);
  const auto setup_end = clock();
  const std::size_t bodies = run.bodies().body_count();
  std::printf("bodies %zu, body particles %zu, threads %d, setup %.2f s\n", bodies,
              run.bodies().member_count(), threads, seconds(setup_start, setup_end));
  std::printf("%5s %10s %12s %9s %9s %12s\n", "step", "time_s", "dt_s", "substeps", "dropped",
              "wall_s");
  double total = 0.0;
  for (int s = 0; s < steps; ++s) {
    const auto start = clock();
    const StepReport report = run.step();
    const double wall = seconds(start, clock());
    total += wall;
    std::printf("%5d %10.6f %12.4e %9d %9llu %12.3f\n", s + 1, run.time(), report.time_step,
                report.dem_substeps, static_cast<unsigned long long>(report.contact_overflow),
                wall);
  }
  double lowest = 1e300;
  for (const RigidBodyState& body : run.bodies().states)
    lowest = body.centre.z < lowest ? body.centre.z : lowest;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%d steps in %.2f s; lowest body centre z = %.5f m; peak resident %.0f MiB\n", steps,
              total, lowest, usage.ru_maxrss / 1024.0);
  return 0;
}
