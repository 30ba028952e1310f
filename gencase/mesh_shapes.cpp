#include "gencase/mesh_shapes.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <memory>
#include <sstream>

#include "gencase/box_shapes.hpp"
#include "geometry/lattice.hpp"
#include "geometry/lattice_mass_properties.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/mesh_section.hpp"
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

// The points within `layers` lattice steps along every axis of a point of `points` (a dilation
// by a cube of side 2 layers + 1; separable: along x, then y, then z). The caller keeps every
// index at least `layers` steps inside the packable range.
std::vector<std::uint64_t> cube_dilation(std::vector<std::uint64_t> points, int layers) {
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<std::uint64_t> grown;
    grown.reserve(points.size() * (2 * layers + 1));
    for (const std::uint64_t key : points) {
      for (int step = -layers; step <= layers; ++step)
        grown.push_back(key + static_cast<std::uint64_t>(step) * key_step(axis));
    }
    std::sort(grown.begin(), grown.end());
    grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
    points.swap(grown);
  }
  return points;
}

// `a` minus `b`, both sorted.
std::vector<std::uint64_t> difference(const std::vector<std::uint64_t>& a,
                                      const std::vector<std::uint64_t>& b) {
  std::vector<std::uint64_t> result;
  result.reserve(a.size());
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(result));
  return result;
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

// The body record shared by 3D and 2D bodies, with the particle and continuous properties.
io::BodyRecord body_record(const MeshDescription& description, std::uint32_t body_index,
                           std::size_t solid_point_count, const geometry::MassProperties& particles,
                           const geometry::MassProperties& continuous) {
  io::BodyRecord body;
  body.index = body_index;
  body.name = description.name;
  body.material = description.material;
  body.density = description.density;
  body.fill = description.fill == BodyFill::shell ? "shell" : "solid";
  body.layers = description.fill == BodyFill::shell ? description.layers : 0;
  body.solid_point_count = solid_point_count;
  body.particles = to_record(particles);
  body.mesh = to_record(continuous);
  body.mesh_file = description.file;
  body.mesh_units = description.units;
  body.scale = description.scale;
  body.rotate_degrees = description.rotate_degrees;
  body.translate = description.translate;
  return body;
}

// 2D cases: the section of the placed mesh by the plane y = 0 on the x-z lattice
// (mesh_section.hpp), with the roles of the 3D path; bodies are moment-matched to the section
// and their properties are per unit depth.
void build_section(const MeshDescription& description, const io::CaseParameters& parameters,
                   std::uint32_t body_index, const geometry::Mesh& mesh, MeshShape& shape) {
  const std::string& name = description.file;
  const geometry::MeshSection section = geometry::slice_mesh_at_y(mesh, 0.0, name);
  const bool is_body = description.role == ShapeRole::body;
  const auto select = [&](geometry::FillMode mode, int layers) {
    return geometry::section_lattice_points(section, parameters.dp, mode, layers, name, is_body);
  };
  const int layers = description.layers;
  geometry::SectionLatticeResult solid;  // bodies: every point of the (matched) solid
  std::size_t interior_count = 0;
  if (description.role == ShapeRole::boundary && description.side == BoxSide::outside) {
    const geometry::SectionLatticeResult walls = select(geometry::FillMode::outer_shell, layers);
    interior_count = walls.interior_count;
    shape.keys = sorted_keys(walls.indices, description);
  } else if (description.role == ShapeRole::boundary && !description.all_layers) {
    const geometry::SectionLatticeResult walls = select(geometry::FillMode::inner_shell, layers);
    interior_count = walls.interior_count;
    shape.keys = sorted_keys(walls.indices, description);
  } else {
    solid = select(geometry::FillMode::solid, 0);
    interior_count = solid.interior_count;
    shape.keys = sorted_keys(solid.indices, description);
    if (is_body) {
      shape.solid_keys = shape.keys;
      shape.added_keys = sorted_keys(solid.added_indices, description);
    }
    if (is_body && description.fill == BodyFill::shell) {
      shape.keys =
          sorted_keys(select(geometry::FillMode::inner_shell, layers).indices, description);
    }
  }
  // The summary's volume is the mesh's; its "leak guard" figure is, in 2D, the particle area
  // (inside points dp²) against the section's area.
  const double area = geometry::section_mass_properties(section).volume;
  shape.summary.volume = geometry::mesh_volume(mesh);
  shape.summary.interior_count = interior_count;
  shape.summary.level_set_relative_error =
      std::abs(double(interior_count) * parameters.dp * parameters.dp - area) / area;
  if (is_body) {
    shape.body = body_record(description, body_index, solid.indices.size(),
                             geometry::section_lattice_mass_properties(
                                 solid.positions, parameters.dp, description.density),
                             geometry::section_mass_properties(section, description.density));
    shape.surface = std::make_shared<const geometry::Mesh>(mesh);
  }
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

  if (parameters.dimensions == 2) {
    build_section(description, parameters, body_index, mesh, shape);
    return shape;
  }

  const geometry::Lattice lattice{parameters.dp, Eigen::Vector3d::Zero()};
  // Each voxelization runs the leak guard; the first one fills the summary.
  bool summarised = false;
  const auto voxelize = [&](geometry::FillMode mode, int layers) {
    geometry::VoxelizeOptions options;
    options.mode = mode;
    options.layers = layers;
    // Bodies: the solid is moment-matched to the mesh (moment_matching.hpp), so the particles'
    // volume, centre and inertia are the mesh's to about one particle.
    options.match_moments = description.role == ShapeRole::body;
    geometry::VoxelizeResult result = geometry::voxelize_mesh(mesh, lattice, options, name);
    if (!summarised) {
      shape.summary.volume = result.mesh_volume;
      shape.summary.level_set_relative_error = result.level_set_relative_error;
      shape.summary.interior_count = result.interior_count;
      summarised = true;
    }
    return result;
  };
  const int layers = description.layers;
  geometry::VoxelizeResult solid;  // bodies: every point inside, for the mass properties
  if (description.role == ShapeRole::boundary && description.side == BoxSide::outside) {
    // Walls outside, from the narrow band only (a tank's interior is never voxelized): the
    // outer shell, plus the cube dilation of the inside points within dp of the surface minus
    // every inside point. The dilation of those points is the dilation of the whole solid
    // outside it: the axis-aligned path from an inside point to an outside point within its
    // cube leaves the solid at a point with a 6-neighbour outside, hence within dp of the
    // surface and within the cube. A dilated point inside the solid lies less than
    // (1 + layers sqrt(3)) dp below the surface, so the inner shell of that depth removes them.
    const int depth = static_cast<int>(std::ceil(1.0 + layers * std::sqrt(3.0)));
    const std::vector<std::uint64_t> inside =
        sorted_keys(voxelize(geometry::FillMode::inner_shell, depth).indices, description);
    const std::vector<std::uint64_t> front =
        sorted_keys(voxelize(geometry::FillMode::inner_shell, 1).indices, description, layers);
    shape.keys =
        merged(sorted_keys(voxelize(geometry::FillMode::outer_shell, layers).indices, description),
               difference(cube_dilation(front, layers), inside));
  } else if (description.role == ShapeRole::boundary && !description.all_layers) {
    shape.keys =
        sorted_keys(voxelize(geometry::FillMode::inner_shell, layers).indices, description);
  } else {
    solid = voxelize(geometry::FillMode::solid, 0);
    shape.keys = sorted_keys(solid.indices, description);
    if (description.role == ShapeRole::body) {
      shape.solid_keys = shape.keys;
      shape.added_keys = sorted_keys(solid.added_indices, description);
    }
    if (description.role == ShapeRole::body && description.fill == BodyFill::shell) {
      shape.keys =
          sorted_keys(voxelize(geometry::FillMode::inner_shell, layers).indices, description);
    }
  }

  if (description.role == ShapeRole::body) {
    shape.body = body_record(
        description, body_index, solid.indices.size(),
        geometry::lattice_mass_properties(solid.positions, parameters.dp, description.density),
        geometry::mesh_mass_properties(mesh, description.density));
    shape.surface = std::make_shared<const geometry::Mesh>(mesh);
  }
  return shape;
}

// The lattice positions of sorted keys (2D: y = 0).
std::vector<Eigen::Vector3d> key_positions(const std::vector<std::uint64_t>& keys, double dp,
                                           int dimensions) {
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(keys.size());
  for (const std::uint64_t key : keys) {
    const LatticeIndex index = unpack_lattice_key(key);
    positions.emplace_back(lattice_coordinate(index[0], dp),
                           dimensions == 2 ? 0.0 : lattice_coordinate(index[1], dp),
                           lattice_coordinate(index[2], dp));
  }
  return positions;
}

}  // namespace

void release_contested_points(std::vector<MeshShape>& shapes, const CaseDescription& description,
                              const io::CaseParameters& parameters) {
  std::vector<BoxShape> wall_boxes;
  for (const BoxDescription& box : description.boxes) {
    if (box.role == ShapeRole::boundary)
      wall_boxes.push_back(BoxShape::from_description(box, parameters.dp, parameters.dimensions));
  }
  for (std::size_t b = 0; b < shapes.size(); ++b) {
    MeshShape& body = shapes[b];
    if (!body.body || body.added_keys.empty()) continue;
    std::vector<std::uint64_t> released;
    for (const std::uint64_t key : body.added_keys) {
      const LatticeIndex index = unpack_lattice_key(key);
      bool contested = false;
      for (const BoxShape& wall : wall_boxes) contested = contested || wall.contains(index);
      for (std::size_t o = 0; o < shapes.size() && !contested; ++o) {
        if (o == b) continue;
        const MeshShape& other = shapes[o];
        const ShapeRole role = description.meshes[other.mesh_index].role;
        if (role == ShapeRole::boundary) {
          contested = other.contains_key(key);
        } else if (role == ShapeRole::body) {
          const bool owns =
              std::binary_search(other.solid_keys.begin(), other.solid_keys.end(), key);
          const bool took =
              std::binary_search(other.added_keys.begin(), other.added_keys.end(), key);
          contested = owns && (o < b || !took);
        }
      }
      if (contested) released.push_back(key);
    }
    if (released.empty()) continue;
    body.keys = difference(body.keys, released);
    body.solid_keys = difference(body.solid_keys, released);
    body.added_keys = difference(body.added_keys, released);
    const MeshDescription& mesh = description.meshes[body.mesh_index];
    const std::vector<Eigen::Vector3d> positions =
        key_positions(body.solid_keys, parameters.dp, parameters.dimensions);
    if (positions.empty()) continue;  // the builder reports the overlap
    body.body->solid_point_count = body.solid_keys.size();
    body.body->particles = to_record(
        parameters.dimensions == 2
            ? geometry::section_lattice_mass_properties(positions, parameters.dp, mesh.density)
            : geometry::lattice_mass_properties(positions, parameters.dp, mesh.density));
  }
}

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
