#include "gencase/mesh_shapes.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <sstream>

#include "geometry/lattice.hpp"
#include "geometry/lattice_mass_properties.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/placement.hpp"
#include "geometry/size_plausibility.hpp"
#include "geometry/voxelize.hpp"

namespace scree::gencase {

namespace {

// What check and repair did, in one line: "none" or "3 vertices joined, 1 hole filled, ...".
std::string describe_repairs(const geometry::RepairReport& report) {
  std::ostringstream out;
  bool any = false;
  const auto add = [&](std::size_t count, const char* what) {
    if (count == 0) return;
    out << (any ? ", " : "") << count << " " << what;
    any = true;
  };
  add(report.vertices_joined, "vertices joined");
  add(report.unused_vertices_removed, "unused vertices removed");
  add(report.degenerate_faces_removed, "degenerate faces removed");
  add(report.duplicate_faces_removed, "duplicate faces removed");
  add(report.non_manifold_vertices_split, "non-manifold vertices split");
  add(report.borders_stitched, "borders stitched");
  add(report.holes_filled, "holes filled");
  add(report.triangles_added, "triangles added");
  add(report.self_intersections_removed, "self-intersections removed");
  add(report.faces_flipped, "faces flipped");
  return any ? out.str() : "none";
}

// The mesh read, scaled per axis, rotated and translated, in metres.
geometry::Mesh import_placed_mesh(const MeshDescription& description) {
  geometry::ImportOptions options;
  options.unit = description.units;  // the placement is applied below (scale may differ per axis)
  geometry::Mesh mesh = geometry::import_mesh(description.resolved_path, options).mesh;
  for (Eigen::Vector3d& vertex : mesh.vertices) {
    for (int axis = 0; axis < 3; ++axis) vertex[axis] *= description.scale[axis];
  }
  geometry::Placement placement;
  placement.rotation_degrees = Eigen::Vector3d(
      description.rotate_degrees[0], description.rotate_degrees[1], description.rotate_degrees[2]);
  placement.translation =
      Eigen::Vector3d(description.translate[0], description.translate[1], description.translate[2]);
  geometry::apply_placement(placement, mesh);
  return mesh;
}

// The points' lattice keys, sorted; `margin` more steps along every axis must stay packable
// (the wall layers grown from them).
std::vector<std::uint64_t> sorted_keys(const std::vector<geometry::LatticeIndex>& indices,
                                       const MeshDescription& description, int margin = 0) {
  std::vector<std::uint64_t> keys;
  keys.reserve(indices.size());
  for (const geometry::LatticeIndex& index : indices) {
    for (int axis = 0; axis < 3; ++axis) {
      if (!index_fits_key(index[axis] - margin) || !index_fits_key(index[axis] + margin)) {
        throw GencaseError(description.location,
                           "the mesh reaches lattice index " + std::to_string(index[axis]) +
                               " along " + "xyz"[axis] +
                               ", beyond the packable range of +-2^20 "
                               "particles; check the units and the placement, or use a larger dp");
      }
    }
    keys.push_back(pack_lattice_key({index[0], index[1], index[2]}));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

// The lattice steps of one axis in key space (x is the low field of a key; see lattice.hpp).
std::uint64_t key_step(int axis) {
  return std::uint64_t{1} << (axis * kLatticeKeyBits);
}

// The points outside `solid` within `layers` lattice steps along every axis of a point of
// `solid` (a dilation by a cube of side 2 layers + 1, minus the solid). Only the solid's
// surface points (a 6-neighbour outside) are dilated: a point within the cube of any solid point
// is within the cube of a surface point, since the axis-aligned path from the solid point to it
// leaves the solid at a surface point inside that cube. The cube is separable: dilate along x,
// then y, then z. Keys stay packable: every index is at least layers steps inside the range.
std::vector<std::uint64_t> cube_dilation_outside(const std::vector<std::uint64_t>& solid,
                                                 int layers) {
  const auto inside = [&](std::uint64_t key) {
    return std::binary_search(solid.begin(), solid.end(), key);
  };
  std::vector<std::uint64_t> front;
  for (const std::uint64_t key : solid) {
    for (int axis = 0; axis < 3; ++axis) {
      if (!inside(key + key_step(axis)) || !inside(key - key_step(axis))) {
        front.push_back(key);
        break;
      }
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<std::uint64_t> grown;
    grown.reserve(front.size() * (2 * layers + 1));
    for (const std::uint64_t key : front) {
      for (int step = -layers; step <= layers; ++step)
        grown.push_back(key + static_cast<std::uint64_t>(step) * key_step(axis));
    }
    std::sort(grown.begin(), grown.end());
    grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
    front.swap(grown);
  }
  std::vector<std::uint64_t> outside;
  outside.reserve(front.size());
  for (const std::uint64_t key : front)
    if (!inside(key)) outside.push_back(key);
  return outside;
}

std::vector<std::uint64_t> merged(const std::vector<std::uint64_t>& a,
                                  const std::vector<std::uint64_t>& b) {
  std::vector<std::uint64_t> result;
  result.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(result));
  return result;
}

io::BodyMassProperties to_record(const geometry::MassProperties& properties) {
  io::BodyMassProperties record;
  record.volume = properties.volume;
  record.mass = properties.mass;
  for (int row = 0; row < 3; ++row) {
    record.centre[row] = properties.centre_of_mass[row];
    for (int column = 0; column < 3; ++column)
      record.inertia[3 * row + column] = properties.inertia_about_centre(row, column);
  }
  return record;
}

MeshShape build(const MeshDescription& description, const io::CaseParameters& parameters,
                std::uint32_t body_index) {
  const std::string& name = description.file;
  geometry::RepairReport repair_report;
  const geometry::Mesh mesh =
      geometry::repair_mesh(import_placed_mesh(description), name, {}, &repair_report);

  MeshShape shape;
  shape.summary.triangles = mesh.triangle_count();
  shape.summary.repairs = describe_repairs(repair_report);
  shape.summary.size_warning =
      geometry::size_warning(geometry::bounding_box(mesh), parameters.dp, name, description.units);

  const geometry::Lattice lattice{parameters.dp, Eigen::Vector3d::Zero()};
  geometry::VoxelizeOptions solid_options;
  solid_options.mode = geometry::FillMode::solid;
  const geometry::VoxelizeResult solid =
      geometry::voxelize_mesh(mesh, lattice, solid_options, name);
  shape.summary.volume = solid.mesh_volume;
  shape.summary.level_set_relative_error = solid.level_set_relative_error;
  shape.summary.interior_count = solid.interior_count;
  const bool walls_outside =
      description.role == ShapeRole::boundary && description.side == BoxSide::outside;
  const std::vector<std::uint64_t> solid_keys =
      sorted_keys(solid.indices, description, walls_outside ? description.layers : 0);

  const auto shell_keys = [&](geometry::FillMode mode, int layers) {
    geometry::VoxelizeOptions options;
    options.mode = mode;
    options.layers = layers;
    return sorted_keys(geometry::voxelize_mesh(mesh, lattice, options, name).indices, description);
  };
  const bool whole_solid =
      description.role == ShapeRole::fluid || description.role == ShapeRole::void_region ||
      (description.role == ShapeRole::boundary && description.side == BoxSide::inside &&
       description.all_layers) ||
      (description.role == ShapeRole::body && description.fill == BodyFill::solid);
  if (whole_solid) {
    shape.keys = solid_keys;
  } else if (walls_outside) {
    shape.keys = merged(shell_keys(geometry::FillMode::outer_shell, description.layers),
                        cube_dilation_outside(solid_keys, description.layers));
  } else {
    shape.keys = shell_keys(geometry::FillMode::inner_shell, description.layers);
  }

  if (description.role == ShapeRole::body) {
    io::BodyRecord body;
    body.index = body_index;
    body.name = description.name;
    body.material = description.material;
    body.density = description.density;
    body.fill = description.fill == BodyFill::shell ? "shell" : "solid";
    body.layers = description.fill == BodyFill::shell ? description.layers : 0;
    body.solid_point_count = solid_keys.size();
    body.particles = to_record(
        geometry::lattice_mass_properties(solid.positions, parameters.dp, description.density));
    body.mesh = to_record(geometry::mesh_mass_properties(mesh, description.density));
    body.mesh_file = description.file;
    body.mesh_units = description.units;
    body.scale = description.scale;
    body.rotate_degrees = description.rotate_degrees;
    body.translate = description.translate;
    shape.body = body;
  }
  return shape;
}

}  // namespace

MeshShape build_mesh_shape(const MeshDescription& description, const io::CaseParameters& parameters,
                           std::uint32_t body_index) {
  try {
    return build(description, parameters, body_index);
  } catch (const GencaseError&) {
    throw;
  } catch (const std::exception& error) {
    // The geometry library's message names the file and says what is wrong.
    throw GencaseError(description.location, error.what());
  }
}

}  // namespace scree::gencase
