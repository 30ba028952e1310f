// Voxelization benchmark: a latitude-longitude sphere of about 1 M triangles written as a
// binary STL, imported, checked and repaired, voxelized into about 10 M lattice particles,
// and its mass properties computed from the particles. Prints seconds per phase and the peak
// resident memory after each phase (getrusage).
//
// Usage: voxelize_benchmark [triangles_millions=1.0] [particles_millions=10.0]
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "geometry/lattice_mass_properties.hpp"
#include "geometry/mesh_export.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/primitive_meshes.hpp"
#include "geometry/voxelize.hpp"

using namespace scree::geometry;

namespace {

double peak_resident_mebibytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

struct Clock {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - start).count();
    start = now;
    return seconds;
  }
};

void row(const char* phase, double seconds, const std::string& note) {
  std::printf("| %-40s | %9.2f | %9.0f | %s\n", phase, seconds, peak_resident_mebibytes(),
              note.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const double triangles_millions = argc > 1 ? std::atof(argv[1]) : 1.0;
  const double particles_millions = argc > 2 ? std::atof(argv[2]) : 10.0;
  const double radius = 1.0;
  // 2 n (n/2 - 1) triangles for n longitude and n/2 latitude segments.
  const int longitude = int(std::lround(std::sqrt(triangles_millions * 1e6)));
  const int latitude = longitude / 2;
  // N = (4/3) pi R^3 / dp^3 particles.
  const double dp = radius * std::cbrt(4.0 / 3.0 * M_PI / (particles_millions * 1e6));

  std::printf("| %-40s | %9s | %9s | %s\n", "phase", "seconds", "peak MiB", "notes");
  std::printf("|%s|%s|%s|%s\n", std::string(42, '-').c_str(), std::string(11, '-').c_str(),
              std::string(11, '-').c_str(), std::string(8, '-').c_str());
  Clock clock, total;
  const Mesh sphere =
      make_uv_sphere(radius, longitude, latitude, Eigen::Vector3d(0.013, -0.021, 0.007));
  row("make sphere mesh", clock.lap(), std::to_string(sphere.triangles.size()) + " triangles");

  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "scree_voxelize_benchmark.stl";
  write_stl_binary(file.string(), sphere);
  row("write binary STL", clock.lap(),
      std::to_string(std::filesystem::file_size(file) >> 20) + " MiB");
  const ImportedMesh imported = import_mesh(file.string());
  std::filesystem::remove(file);
  row("import (assimp)", clock.lap(), std::to_string(imported.mesh.vertices.size()) + " vertices");

  RepairReport report;
  const Mesh repaired = repair_mesh(imported.mesh, "benchmark sphere", {}, &report);
  row("check and repair (CGAL)", clock.lap(),
      std::string(report.closed ? "closed" : "open") + ", " +
          std::to_string(report.self_intersecting_pairs) + " self-intersections");

  const MassProperties continuous = mesh_mass_properties(repaired);
  row("mesh mass properties", clock.lap(), "");

  Lattice lattice;
  lattice.spacing = dp;
  const VoxelizeResult voxels = voxelize_mesh(repaired, lattice, {}, "benchmark sphere");
  const double voxelize_seconds = clock.lap();
  char note[160];
  std::snprintf(note, sizeof(note), "dp = %.5g m, D/dp = %.0f", dp, 2 * radius / dp);
  row("  level set (meshToSignedDistanceField)", voxels.seconds_level_set, note);
  row("  interior mask + volumes", voxels.seconds_interior_mask, "");
  std::snprintf(note, sizeof(note), "%zu particles", voxels.indices.size());
  row("  tiles to voxels + point list", voxels.seconds_points, note);
  std::snprintf(note, sizeof(note), "count volume off by %.3f %%, level set by %.3f %%",
                100 * voxels.count_relative_error, 100 * voxels.level_set_relative_error);
  row("voxelize (OpenVDB), total", voxelize_seconds, note);

  const MassProperties discrete = lattice_mass_properties(voxels.positions, dp, 1.0);
  std::snprintf(note, sizeof(note), "Izz particles / mesh - 1 = %.2e",
                discrete.inertia_about_centre(2, 2) / continuous.inertia_about_centre(2, 2) - 1);
  row("lattice mass properties", clock.lap(), note);
  row("total", total.lap(), "");
  return 0;
}
