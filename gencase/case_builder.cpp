#include "gencase/case_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "gencase/box_shapes.hpp"
#include "gencase/initial_fields.hpp"
#include "gencase/lattice.hpp"
#include "gencase/memory_guard.hpp"
#include "gencase/mesh_shapes.hpp"
#include "gencase/parameter_resolution.hpp"
#include "solver/physics/particle_kind.hpp"

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
#include "gencase/debris_field.hpp"
#endif

namespace scree::gencase {

namespace {

// particle_kind.hpp: the upper 24 bits of a kind hold the body index.
constexpr std::uint32_t kMaximumBodyCount = std::uint32_t{1} << 24;

// Meshes need the geometry library (import, repair, voxelization); without it they are an
// error that says so, never silently ignored.
std::vector<MeshShape> build_mesh_shapes(const CaseDescription& description,
                                         const io::CaseParameters& parameters) {
  std::vector<MeshShape> shapes;
  std::uint32_t body_count = 0;
  for (std::size_t i = 0; i < description.meshes.size(); ++i) {
    const MeshDescription& mesh = description.meshes[i];
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
    shapes.push_back(build_mesh_shape(mesh, parameters, body_count));
    shapes.back().mesh_index = i;
    if (mesh.role == ShapeRole::body && ++body_count > kMaximumBodyCount) {
      throw GencaseError(mesh.location, "more than " + std::to_string(kMaximumBodyCount) +
                                            " bodies; the particle kind holds a 24-bit body index");
    }
#else
    (void)parameters;
    (void)body_count;
    throw GencaseError(
        mesh.location,
        "mesh support requires the geometry library; this scree-gencase was built "
        "without it (configure with -DSCREE_WITH_GEOMETRY=ON) or use <box> elements");
#endif
  }
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  release_contested_points(shapes, description, parameters);  // bodies vs walls, bodies
#endif
  return shapes;
}

struct IndexedShape {
  std::size_t box_index;  // into CaseDescription::boxes
  BoxShape shape;
};

bool any_contains(const std::vector<IndexedShape>& shapes, std::size_t end,
                  const LatticeIndex& index) {
  for (std::size_t i = 0; i < end; ++i)
    if (shapes[i].shape.contains(index)) return true;
  return false;
}

// Throws when the particle at `index` lies outside the domain.
class DomainCheck {
 public:
  explicit DomainCheck(const io::CaseParameters& p) : p_(p) {}

  void require_inside(const LatticeIndex& index, const SourceLocation& location, ShapeRole role,
                      const char* shape) const {
    for (int axis = 0; axis < 3; ++axis) {
      if (p_.dimensions == 2 && axis == 1) continue;
      const double coordinate = lattice_coordinate(index[axis], p_.dp);
      const double slack = 1e-9 * p_.dp;
      if (coordinate >= p_.domain_min[axis] - slack && coordinate <= p_.domain_max[axis] + slack)
        continue;
      std::ostringstream message;
      message << "a " << shape_role_name(role) << " particle at "
              << "xyz"[axis] << " = " << coordinate << " lies outside the domain ["
              << p_.domain_min[axis] << ", " << p_.domain_max[axis]
              << "] of <geometry>; enlarge domain_min/domain_max (wall "
              << "layers reach layers*dp beyond a tank) or move the " << shape;
      throw GencaseError(location, message.str());
    }
  }
  void require_inside(const LatticeIndex& index, const BoxDescription& box) const {
    require_inside(index, box.location, box.role, "box");
  }
  void require_inside(const LatticeIndex& index, const MeshDescription& mesh) const {
    require_inside(index, mesh.location, mesh.role, "mesh");
  }

 private:
  const io::CaseParameters& p_;
};

std::string describe_point(const LatticeIndex& index, double dp) {
  std::ostringstream out;
  out << "(" << lattice_coordinate(index[0], dp) << ", " << lattice_coordinate(index[1], dp) << ", "
      << lattice_coordinate(index[2], dp) << ")";
  return out.str();
}

std::string describe_shape(const SourceLocation& location, const char* role,
                           const std::string& detail) {
  return std::string("the ") + role + " " + location.element + " at line " +
         std::to_string(location.line) + detail;
}

// Appends a zero-filled field of `components` values per particle to `frame` and writes values
// straight into its bytes (little-endian host, as the frame format is).
template <class T>
class FieldFiller {
 public:
  FieldFiller(io::Frame& frame, const std::string& name, std::uint32_t components) {
    io::FrameField field;
    field.name = name;
    field.type = io::field_type_of<T>();
    field.components = components;
    field.bytes.resize(frame.particle_count * components * sizeof(T));
    frame.fields.push_back(std::move(field));
    bytes_ = frame.fields.back().bytes.data();
  }
  void set(std::uint64_t value_index, T value) {
    std::memcpy(bytes_ + value_index * sizeof(T), &value, sizeof(T));
  }

 private:
  std::uint8_t* bytes_ = nullptr;
};

}  // namespace

GeneratedCase build_case(const CaseDescription& description) {
  GeneratedCase result;
  io::CaseParameters p = description.parameters;
  GenerationStatistics& statistics = result.statistics;
  statistics.particles_per_box.assign(description.boxes.size(), 0);
  statistics.particles_per_mesh.assign(description.meshes.size(), 0);

  std::vector<IndexedShape> boundary_shapes, fluid_shapes, void_shapes;
  for (std::size_t i = 0; i < description.boxes.size(); ++i) {
    const BoxDescription& box = description.boxes[i];
    IndexedShape shape{i, BoxShape::from_description(box, p.dp, p.dimensions)};
    if (box.role == ShapeRole::boundary) boundary_shapes.push_back(std::move(shape));
    if (box.role == ShapeRole::fluid) fluid_shapes.push_back(std::move(shape));
    if (box.role == ShapeRole::void_region) void_shapes.push_back(std::move(shape));
  }
  // Meshes: imported, repaired and voxelized (each error names the mesh's element and file).
  std::vector<MeshShape> boundary_meshes, fluid_meshes, void_meshes, body_meshes;
  for (MeshShape& shape : build_mesh_shapes(description, p)) {
    statistics.meshes.push_back(shape.summary);
    switch (description.meshes[shape.mesh_index].role) {
      case ShapeRole::boundary:
        boundary_meshes.push_back(std::move(shape));
        break;
      case ShapeRole::fluid:
        fluid_meshes.push_back(std::move(shape));
        break;
      case ShapeRole::void_region:
        void_meshes.push_back(std::move(shape));
        break;
      case ShapeRole::body:
        body_meshes.push_back(std::move(shape));
        break;
    }
  }
  if (fluid_shapes.empty() && fluid_meshes.empty()) {
    throw GencaseError(description.geometry_location,
                       "the case has no fluid; add <box role=\"fluid\" min=\"...\" max=\"...\"/>");
  }
  // Each box's particle count is known before any is generated: refuse early what could not
  // be numbered (uint32 ids) instead of running out of memory.
  for (const auto* shapes : {&boundary_shapes, &fluid_shapes}) {
    for (const IndexedShape& s : *shapes) {
      if (s.shape.count() > std::numeric_limits<std::uint32_t>::max()) {
        throw GencaseError(description.boxes[s.box_index].location,
                           "the box alone asks for " + std::to_string(s.shape.count()) +
                               " particles, more than 2^32; use a larger dp");
      }
    }
  }
  // The memory the particles will take, known from the same counts: refuse a case too fine for
  // the machine before allocating it (memory_guard.hpp).
  {
    std::uint64_t boundary = 0, body = 0, fluid = 0;
    for (const IndexedShape& s : boundary_shapes) boundary += s.shape.count();
    for (const MeshShape& s : boundary_meshes) boundary += s.keys.size();
    for (const MeshShape& s : body_meshes) body += s.keys.size();
    for (const IndexedShape& s : fluid_shapes) fluid += s.shape.count();
    for (const MeshShape& s : fluid_meshes) fluid += s.keys.size();
    require_memory(estimate_generation_memory(boundary, body, fluid), read_available_memory(),
                   description.geometry_location, "generating the particles",
                   coarsen_remedy(p.dp, p.dimensions));
  }
  const DomainCheck domain(p);
  const auto in_boundary_mesh = [&](std::uint64_t key, std::size_t end) {
    for (std::size_t i = 0; i < end; ++i)
      if (boundary_meshes[i].contains_key(key)) return true;
    return false;
  };

  // Boundary particles: each lattice point once, in lattice order.
  std::vector<std::uint64_t> boundary_keys;
  {
    std::uint64_t capacity = 0;
    for (const IndexedShape& s : boundary_shapes) capacity += s.shape.count();
    for (const MeshShape& s : boundary_meshes) capacity += s.keys.size();
    boundary_keys.reserve(capacity);
  }
  for (std::size_t i = 0; i < boundary_shapes.size(); ++i) {
    const BoxDescription& box = description.boxes[boundary_shapes[i].box_index];
    std::uint64_t& placed = statistics.particles_per_box[boundary_shapes[i].box_index];
    boundary_shapes[i].shape.for_each_index([&](const LatticeIndex& index) {
      if (any_contains(boundary_shapes, i, index)) return;  // an earlier boundary box has it
      domain.require_inside(index, box);
      boundary_keys.push_back(pack_lattice_key(index));
      ++placed;
    });
  }
  for (std::size_t i = 0; i < boundary_meshes.size(); ++i) {
    const MeshDescription& mesh = description.meshes[boundary_meshes[i].mesh_index];
    std::uint64_t& placed = statistics.particles_per_mesh[boundary_meshes[i].mesh_index];
    for (const std::uint64_t key : boundary_meshes[i].keys) {
      const LatticeIndex index = unpack_lattice_key(key);
      if (any_contains(boundary_shapes, boundary_shapes.size(), index) || in_boundary_mesh(key, i))
        continue;  // a boundary box or an earlier boundary mesh has it
      domain.require_inside(index, mesh);
      boundary_keys.push_back(key);
      ++placed;
    }
  }
  if (!std::is_sorted(boundary_keys.begin(), boundary_keys.end()))
    std::sort(boundary_keys.begin(), boundary_keys.end());

  // Body particles: a body never overlaps another body (all body points sorted together: a
  // repeated key is an overlap, reported at the later body in the file) or a wall.
  {
    std::vector<std::pair<std::uint64_t, std::size_t>> body_points;
    for (std::size_t b = 0; b < body_meshes.size(); ++b)
      for (const std::uint64_t key : body_meshes[b].keys) body_points.emplace_back(key, b);
    std::sort(body_points.begin(), body_points.end());
    for (std::size_t i = 1; i < body_points.size(); ++i) {
      if (body_points[i].first != body_points[i - 1].first) continue;
      const MeshDescription& earlier =
          description.meshes[body_meshes[body_points[i - 1].second].mesh_index];
      const MeshDescription& later =
          description.meshes[body_meshes[body_points[i].second].mesh_index];
      throw GencaseError(later.location,
                         "body '" + later.name + "' (" + later.file + ") overlaps " +
                             describe_shape(earlier.location, "body",
                                            " ('" + earlier.name + "', " + earlier.file + ")") +
                             " at the lattice point " +
                             describe_point(unpack_lattice_key(body_points[i].first), p.dp) +
                             "; a body may not overlap walls or other bodies: move or shrink "
                             "one of them");
    }
  }
  // Debris fields (debris_field.hpp): rocks kept clear of walls, mesh bodies, voids and the
  // rocks of earlier fields; their bodies follow the mesh bodies.
  std::vector<std::uint64_t> debris_keys;  // every rock point of every field, sorted
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  std::vector<DebrisField> debris_fields;
  std::uint32_t debris_body_count = 0;
  for (const DebrisDescription& debris : description.debris) {
    const auto blocked = [&](const LatticeIndex& index) {
      for (int axis = 0; axis < 3; ++axis)
        if (!index_fits_key(index[axis])) return true;
      const std::uint64_t key = pack_lattice_key(index);
      if (std::binary_search(boundary_keys.begin(), boundary_keys.end(), key) ||
          std::binary_search(debris_keys.begin(), debris_keys.end(), key))
        return true;
      for (const MeshShape& body : body_meshes)
        if (body.occupies_key(key)) return true;
      for (const IndexedShape& void_shape : void_shapes)
        if (void_shape.shape.contains(index)) return true;
      for (const MeshShape& void_mesh : void_meshes)
        if (void_mesh.contains_key(key)) return true;
      return false;
    };
    debris_fields.push_back(build_debris_field(
        debris, p, blocked, static_cast<std::uint32_t>(body_meshes.size()) + debris_body_count));
    debris_body_count += static_cast<std::uint32_t>(debris_fields.back().rocks.size());
    if (body_meshes.size() + debris_body_count > kMaximumBodyCount) {
      throw GencaseError(debris.location, "more than " + std::to_string(kMaximumBodyCount) +
                                              " bodies; the particle kind holds a 24-bit body "
                                              "index");
    }
    std::vector<std::uint64_t> field_keys;
    for (const DebrisRock& rock : debris_fields.back().rocks) {
      const std::vector<std::uint64_t>& occupied =
          rock.solid_keys.empty() ? rock.keys : rock.solid_keys;
      field_keys.insert(field_keys.end(), occupied.begin(), occupied.end());
    }
    std::sort(field_keys.begin(), field_keys.end());
    std::vector<std::uint64_t> merged_keys;
    merged_keys.reserve(debris_keys.size() + field_keys.size());
    std::merge(debris_keys.begin(), debris_keys.end(), field_keys.begin(), field_keys.end(),
               std::back_inserter(merged_keys));
    debris_keys.swap(merged_keys);
  }
#endif
  io::BodyTable bodies;
  std::uint64_t body_total = 0;
  for (std::size_t b = 0; b < body_meshes.size(); ++b) {
    const MeshShape& body = body_meshes[b];
    const MeshDescription& mesh = description.meshes[body.mesh_index];
    for (const std::uint64_t key : body.keys) {
      const LatticeIndex index = unpack_lattice_key(key);
      std::string other;
      for (const IndexedShape& wall : boundary_shapes) {
        if (!wall.shape.contains(index)) continue;
        other = describe_shape(description.boxes[wall.box_index].location, "boundary", "");
        break;
      }
      for (std::size_t i = 0; other.empty() && i < boundary_meshes.size(); ++i) {
        if (!boundary_meshes[i].contains_key(key)) continue;
        const MeshDescription& wall = description.meshes[boundary_meshes[i].mesh_index];
        other = describe_shape(wall.location, "boundary", " (" + wall.file + ")");
      }
      if (!other.empty()) {
        throw GencaseError(mesh.location,
                           "body '" + mesh.name + "' (" + mesh.file + ") overlaps " + other +
                               " at the lattice point " + describe_point(index, p.dp) +
                               "; a body may not overlap walls or other bodies: move or shrink "
                               "one of them");
      }
      domain.require_inside(index, mesh);
    }
    io::BodyRecord record = *body.body;
    record.particle_count = body.keys.size();
    statistics.particles_per_mesh[body.mesh_index] = body.keys.size();
    body_total += body.keys.size();
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
    if (body.surface) result.body_surfaces.push_back({record.index, *body.surface});
#endif
    bodies.bodies.push_back(record);
  }
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  for (DebrisField& field : debris_fields) {
    for (DebrisRock& rock : field.rocks) {
      for (const std::uint64_t key : rock.keys)
        domain.require_inside(unpack_lattice_key(key), field.report.location, ShapeRole::body,
                              "debris region");
      body_total += rock.keys.size();
      result.body_surfaces.push_back({rock.record.index, std::move(rock.surface)});
      bodies.bodies.push_back(std::move(rock.record));
    }
    statistics.debris.push_back(std::move(field.report));
  }
#endif

  // Fluid particles, with the fluid shape each came from (for its density): boundary and bodies
  // win over fluid, void removes fluid.
  const auto fluid_point_survives = [&](const LatticeIndex& index, std::uint64_t key) {
    if (any_contains(boundary_shapes, boundary_shapes.size(), index) ||
        in_boundary_mesh(key, boundary_meshes.size())) {
      ++statistics.fluid_removed_by_boundary;
      return false;
    }
    for (const MeshShape& body : body_meshes) {
      if (!body.occupies_key(key)) continue;  // a shell body's hollow holds no fluid either
      ++statistics.fluid_removed_by_body;
      return false;
    }
    if (std::binary_search(debris_keys.begin(), debris_keys.end(), key)) {
      ++statistics.fluid_removed_by_body;
      return false;
    }
    for (const IndexedShape& void_shape : void_shapes) {
      if (!void_shape.shape.contains(index)) continue;
      ++statistics.fluid_removed_by_void;
      ++statistics.particles_per_box[void_shape.box_index];
      return false;
    }
    for (const MeshShape& void_mesh : void_meshes) {
      if (!void_mesh.contains_key(key)) continue;
      ++statistics.fluid_removed_by_void;
      ++statistics.particles_per_mesh[void_mesh.mesh_index];
      return false;
    }
    return true;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> fluid_points;
  {
    std::uint64_t capacity = 0;
    for (const IndexedShape& s : fluid_shapes) capacity += s.shape.count();
    for (const MeshShape& s : fluid_meshes) capacity += s.keys.size();
    fluid_points.reserve(capacity);
  }
  for (std::size_t i = 0; i < fluid_shapes.size(); ++i) {
    const BoxDescription& box = description.boxes[fluid_shapes[i].box_index];
    std::uint64_t& placed = statistics.particles_per_box[fluid_shapes[i].box_index];
    fluid_shapes[i].shape.for_each_index([&](const LatticeIndex& index) {
      if (any_contains(fluid_shapes, i, index)) return;  // an earlier fluid box has it
      const std::uint64_t key = pack_lattice_key(index);
      if (!fluid_point_survives(index, key)) return;
      domain.require_inside(index, box);
      fluid_points.emplace_back(key, static_cast<std::uint32_t>(i));
      ++placed;
    });
  }
  // Fluid meshes come after the fluid boxes (sources numbered after them; density rhop0).
  for (std::size_t i = 0; i < fluid_meshes.size(); ++i) {
    const MeshDescription& mesh = description.meshes[fluid_meshes[i].mesh_index];
    std::uint64_t& placed = statistics.particles_per_mesh[fluid_meshes[i].mesh_index];
    for (const std::uint64_t key : fluid_meshes[i].keys) {
      const LatticeIndex index = unpack_lattice_key(key);
      if (any_contains(fluid_shapes, fluid_shapes.size(), index)) continue;
      bool earlier = false;
      for (std::size_t j = 0; j < i && !earlier; ++j) earlier = fluid_meshes[j].contains_key(key);
      if (earlier || !fluid_point_survives(index, key)) continue;
      domain.require_inside(index, mesh);
      fluid_points.emplace_back(key, static_cast<std::uint32_t>(fluid_shapes.size() + i));
      ++placed;
    }
  }
  if (fluid_points.empty()) {
    throw GencaseError(description.geometry_location,
                       "every fluid point is covered by a boundary, body or void shape (" +
                           std::to_string(statistics.fluid_removed_by_boundary) + " by boundary, " +
                           std::to_string(statistics.fluid_removed_by_body) + " by bodies, " +
                           std::to_string(statistics.fluid_removed_by_void) +
                           " by void), so the case has no fluid; move the fluid shape");
  }
  if (!std::is_sorted(fluid_points.begin(), fluid_points.end()))
    std::sort(fluid_points.begin(), fluid_points.end());

  const std::uint64_t total = boundary_keys.size() + body_total + fluid_points.size();
  if (total > std::numeric_limits<std::uint32_t>::max()) {
    throw GencaseError(description.geometry_location, "more than 2^32 particles (" +
                                                          std::to_string(total) +
                                                          "); ids are uint32, use a larger dp");
  }
  statistics.boundary_count = boundary_keys.size();
  statistics.body_count = body_total;
  statistics.fluid_count = fluid_points.size();

  // Resolved parameters: sorted by z first, so the fluid's z extent is at the ends.
  FluidExtent extent;
  extent.min_z = lattice_coordinate(unpack_lattice_key(fluid_points.front().first)[2], p.dp);
  extent.max_z = lattice_coordinate(unpack_lattice_key(fluid_points.back().first)[2], p.dp);
  try {
    resolve_parameters(p, description.speed_of_sound_given, description.fluid_height, extent,
                       statistics.fluid_count, statistics.boundary_count + statistics.body_count);
  } catch (const std::invalid_argument& error) {
    throw GencaseError(description.constants_location, error.what());
  }
  try {
    io::validate_case_parameters(p, "resolved parameters");
  } catch (const std::invalid_argument& error) {
    throw GencaseError(description.case_location,
                       std::string(error.what()) + " (fix the case XML accordingly)");
  }

  // The initial frame.
  io::Frame& frame = result.data.particles;
  frame.particle_count = total;
  frame.dimensions = static_cast<std::uint32_t>(p.dimensions);
  frame.metadata["generator"] = "scree-gencase";
  frame.metadata["case_file"] = description.source_file;

  // Each field is filled in place in the frame's own bytes (no second copy of the particle
  // data: at 15 M particles that is most of the time and memory). Order: boundary, then each
  // body in index order, then fluid.
  const std::uint64_t boundary_total = boundary_keys.size();
  const std::uint64_t fluid_start = boundary_total + body_total;
  frame.fields.reserve(5);  // so that no field moves while a FieldFiller points into it
  FieldFiller<std::uint32_t> ids(frame, "id", 1);
  for (std::uint64_t i = 0; i < total; ++i) ids.set(i, static_cast<std::uint32_t>(i));

  FieldFiller<std::uint32_t> kinds(frame, "kind", 1);
  for (std::uint64_t i = 0; i < boundary_total; ++i)
    kinds.set(i, make_particle_kind(ParticleType::boundary));
  {
    std::uint64_t particle = boundary_total;
    for (std::uint32_t b = 0; b < body_meshes.size(); ++b) {
      for (std::size_t k = 0; k < body_meshes[b].keys.size(); ++k)
        kinds.set(particle++, make_particle_kind(ParticleType::body, b));
    }
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
    std::uint32_t b = static_cast<std::uint32_t>(body_meshes.size());
    for (const DebrisField& field : debris_fields) {
      for (const DebrisRock& rock : field.rocks) {
        for (std::size_t k = 0; k < rock.keys.size(); ++k)
          kinds.set(particle++, make_particle_kind(ParticleType::body, b));
        ++b;
      }
    }
#endif
  }
  for (std::uint64_t i = fluid_start; i < total; ++i)
    kinds.set(i, make_particle_kind(ParticleType::fluid));

  FieldFiller<double> positions(frame, "position", 3);
  const auto store_position = [&](std::uint64_t particle, std::uint64_t key) {
    const LatticeIndex index = unpack_lattice_key(key);
    positions.set(3 * particle + 0, lattice_coordinate(index[0], p.dp));
    positions.set(3 * particle + 1, p.dimensions == 2 ? 0.0 : lattice_coordinate(index[1], p.dp));
    positions.set(3 * particle + 2, lattice_coordinate(index[2], p.dp));
  };
  for (std::uint64_t i = 0; i < boundary_total; ++i) store_position(i, boundary_keys[i]);
  boundary_keys = {};
  {
    std::uint64_t particle = boundary_total;
    for (const MeshShape& body : body_meshes)
      for (const std::uint64_t key : body.keys) store_position(particle++, key);
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
    for (const DebrisField& field : debris_fields)
      for (const DebrisRock& rock : field.rocks)
        for (const std::uint64_t key : rock.keys) store_position(particle++, key);
#endif
  }
  for (std::uint64_t i = 0; i < fluid_points.size(); ++i)
    store_position(fluid_start + i, fluid_points[i].first);

  FieldFiller<float> velocities(frame, "velocity", 3);  // zero-initialised: at rest

  // Density: rhop0, or hydrostatic from the top of the fluid box's own column.
  FieldFiller<float> densities(frame, "density", 1);
  for (std::uint64_t i = 0; i < total; ++i)
    densities.set(i, static_cast<float>(p.reference_density));
  for (std::uint64_t i = 0; i < fluid_points.size(); ++i) {
    const std::uint32_t source = fluid_points[i].second;
    if (source >= fluid_shapes.size()) continue;  // a fluid mesh: rhop0
    const BoxDescription& box = description.boxes[fluid_shapes[source].box_index];
    if (!box.hydrostatic) continue;
    const double z = lattice_coordinate(unpack_lattice_key(fluid_points[i].first)[2], p.dp);
    densities.set(fluid_start + i, static_cast<float>(hydrostatic_density(p, box.max[2] - z)));
  }

  apply_fluid_initial_fields(description, p, frame);  // <velocity>, <pressure> of fluid boxes
  if (!bodies.bodies.empty()) {
    result.data.bodies = std::move(bodies);
    result.data.materials = description.materials;  // materials.txt: the bodies' and the walls'
  }
  result.data.parameters = p;
  return result;
}

}  // namespace scree::gencase
