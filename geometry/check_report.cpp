#include "geometry/check_report.hpp"

#include <exception>
#include <iomanip>

#include "geometry/mesh_import.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/voxelize.hpp"

namespace scree::geometry {
namespace {

std::string yes_no(bool value) {
  return value ? "yes" : "no";
}

void print_vector(std::ostream& out, const Eigen::Vector3d& v) {
  out << v.x() << ' ' << v.y() << ' ' << v.z();
}

}  // namespace

void print_repair_report(const RepairReport& r, std::ostream& out) {
  out << std::setprecision(6);
  out << "mesh:                 " << r.name << '\n';
  out << "triangles:            " << r.triangles_before << " read, " << r.triangles_after
      << " after repair\n";
  out << "vertices:             " << r.vertices_before << " read, " << r.vertices_after
      << " after repair\n";
  out << "bounding box (m):     min ";
  print_vector(out, r.bounding_box.minimum);
  out << "  max ";
  print_vector(out, r.bounding_box.maximum);
  out << "\nextent (m):           ";
  print_vector(out, r.bounding_box.extent());
  out << "\nsurface area (m^2):   " << r.surface_area << '\n';
  out << "volume (m^3):         " << r.volume << '\n';
  out << "closed:               " << yes_no(r.closed) << " (input: " << r.border_edges_before
      << " border edges)\n";
  out << "manifold:             " << yes_no(r.manifold)
      << " (input: " << r.non_manifold_edges_before << " non-manifold edges, "
      << r.non_manifold_vertices_split << " vertices split)\n";
  out << "self-intersections:   "
      << (r.closed ? std::to_string(r.self_intersecting_pairs) + " pairs remain, " +
                         std::to_string(r.self_intersections_removed) + " removed"
                   : std::string("not checked (open)"))
      << '\n';
  out << "orientation:          " << r.inconsistent_edges_before
      << " inconsistent edges in the input, " << r.faces_flipped << " faces flipped\n";
  out << "degenerate faces:     " << r.degenerate_faces_removed << " removed\n";
  out << "duplicate faces:      " << r.duplicate_faces_removed << " removed\n";
  out << "holes:                " << r.holes_found << " found, " << r.holes_filled << " filled ("
      << r.triangles_added << " triangles added)\n";
  for (const std::string& line : r.lines) out << "  - " << line << '\n';
  out << "usable:               " << yes_no(r.usable) << '\n';
  if (!r.usable) out << "problem:              " << r.problem << '\n';
}

int run_mesh_check(const std::string& path, const std::string& unit, std::ostream& out) {
  ImportedMesh imported;
  try {
    ImportOptions options;
    options.unit = unit;
    imported = import_mesh(path, options);
  } catch (const std::exception& error) {
    out << "error: " << error.what() << '\n';
    return 2;
  }
  out << "file:                 " << path << " (units: " << unit << ", " << imported.source_meshes
      << " mesh(es) merged)\n";
  if (imported.skipped_primitives > 0) {
    out << "skipped:              " << imported.skipped_primitives << " points/lines (not faces)\n";
  }
  RepairResult repaired;
  try {
    repaired = check_and_repair_mesh(imported.mesh, path);
  } catch (const std::exception& error) {
    out << "error: " << error.what() << '\n';
    return 1;
  }
  print_repair_report(repaired.report, out);
  if (!repaired.report.usable) return 1;

  const MassProperties properties = mesh_mass_properties(repaired.mesh);
  out << "centroid (m):         ";
  print_vector(out, properties.centre_of_mass);
  out << "\ninertia / density (m^5, about the centroid):\n";
  for (int row = 0; row < 3; ++row) {
    out << "  ";
    print_vector(out, properties.inertia_about_centre.row(row).transpose());
    out << '\n';
  }
  const double smallest = repaired.report.bounding_box.extent().minCoeff();
  Lattice lattice;
  lattice.spacing = smallest / 20.0;
  try {
    const VoxelizeResult voxels = voxelize_mesh(repaired.mesh, lattice, {}, path);
    out << "voxelization check:   dp = " << lattice.spacing
        << " m (20 across the smallest extent): " << voxels.interior_count
        << " particles, count volume off by " << 100.0 * voxels.count_relative_error
        << " %, level-set volume off by " << 100.0 * voxels.level_set_relative_error << " %\n";
  } catch (const std::exception& error) {
    out << "voxelization check:   failed: " << error.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace scree::geometry
