#include "gencase/case_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "gencase/box_shapes.hpp"
#include "gencase/lattice.hpp"
#include "gencase/parameter_resolution.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::gencase {

namespace {

// The extension point for <mesh>: geometry/ will voxelize meshes onto the same lattice and
// hand back lattice indices to merge with the boxes' ones. Until that is wired in, a mesh is
// an error that says so, never silently ignored.
[[noreturn]] void reject_mesh(const MeshDescription& mesh) {
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  throw GencaseError(mesh.location,
                     "meshes are not wired into scree-gencase yet (boxes only); describe the "
                     "shape with <box> elements for now");
#else
  throw GencaseError(mesh.location,
                     "mesh support requires the geometry library; this scree-gencase was built "
                     "without it (configure with -DSCREE_WITH_GEOMETRY=ON) or use <box> elements");
#endif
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

  void require_inside(const LatticeIndex& index, const BoxDescription& box) const {
    for (int axis = 0; axis < 3; ++axis) {
      if (p_.dimensions == 2 && axis == 1) continue;
      const double coordinate = lattice_coordinate(index[axis], p_.dp);
      const double slack = 1e-9 * p_.dp;
      if (coordinate >= p_.domain_min[axis] - slack && coordinate <= p_.domain_max[axis] + slack)
        continue;
      std::ostringstream message;
      message << "a " << shape_role_name(box.role) << " particle at "
              << "xyz"[axis] << " = " << coordinate << " lies outside the domain ["
              << p_.domain_min[axis] << ", " << p_.domain_max[axis]
              << "] of <geometry>; enlarge domain_min/domain_max (wall "
              << "layers reach layers*dp beyond a tank) or move the box";
      throw GencaseError(box.location, message.str());
    }
  }

 private:
  const io::CaseParameters& p_;
};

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
  if (!description.meshes.empty()) reject_mesh(description.meshes.front());

  GeneratedCase result;
  io::CaseParameters p = description.parameters;
  GenerationStatistics& statistics = result.statistics;
  statistics.particles_per_box.assign(description.boxes.size(), 0);

  std::vector<IndexedShape> boundary_shapes, fluid_shapes, void_shapes;
  for (std::size_t i = 0; i < description.boxes.size(); ++i) {
    const BoxDescription& box = description.boxes[i];
    IndexedShape shape{i, BoxShape::from_description(box, p.dp, p.dimensions)};
    if (box.role == ShapeRole::boundary) boundary_shapes.push_back(std::move(shape));
    if (box.role == ShapeRole::fluid) fluid_shapes.push_back(std::move(shape));
    if (box.role == ShapeRole::void_region) void_shapes.push_back(std::move(shape));
  }
  if (fluid_shapes.empty()) {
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
  const DomainCheck domain(p);

  // Boundary particles: each lattice point once, in lattice order.
  std::vector<std::uint64_t> boundary_keys;
  {
    std::uint64_t capacity = 0;
    for (const IndexedShape& s : boundary_shapes) capacity += s.shape.count();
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
  if (!std::is_sorted(boundary_keys.begin(), boundary_keys.end()))
    std::sort(boundary_keys.begin(), boundary_keys.end());

  // Fluid particles, with the fluid box each came from (for its density).
  std::vector<std::pair<std::uint64_t, std::uint32_t>> fluid_points;
  {
    std::uint64_t capacity = 0;
    for (const IndexedShape& s : fluid_shapes) capacity += s.shape.count();
    fluid_points.reserve(capacity);
  }
  for (std::size_t i = 0; i < fluid_shapes.size(); ++i) {
    const BoxDescription& box = description.boxes[fluid_shapes[i].box_index];
    std::uint64_t& placed = statistics.particles_per_box[fluid_shapes[i].box_index];
    fluid_shapes[i].shape.for_each_index([&](const LatticeIndex& index) {
      if (any_contains(fluid_shapes, i, index)) return;  // an earlier fluid box has it
      if (any_contains(boundary_shapes, boundary_shapes.size(), index)) {
        ++statistics.fluid_removed_by_boundary;  // boundary wins over fluid
        return;
      }
      for (const IndexedShape& void_shape : void_shapes) {
        if (!void_shape.shape.contains(index)) continue;
        ++statistics.fluid_removed_by_void;  // void removes fluid
        ++statistics.particles_per_box[void_shape.box_index];
        return;
      }
      domain.require_inside(index, box);
      fluid_points.emplace_back(pack_lattice_key(index), static_cast<std::uint32_t>(i));
      ++placed;
    });
  }
  if (fluid_points.empty()) {
    throw GencaseError(description.geometry_location,
                       "every fluid point is covered by a boundary or void box (" +
                           std::to_string(statistics.fluid_removed_by_boundary) + " by boundary, " +
                           std::to_string(statistics.fluid_removed_by_void) +
                           " by void), so the case has no fluid; move the fluid box");
  }
  if (!std::is_sorted(fluid_points.begin(), fluid_points.end()))
    std::sort(fluid_points.begin(), fluid_points.end());

  const std::uint64_t total = boundary_keys.size() + fluid_points.size();
  if (total > std::numeric_limits<std::uint32_t>::max()) {
    throw GencaseError(description.geometry_location, "more than 2^32 particles (" +
                                                          std::to_string(total) +
                                                          "); ids are uint32, use a larger dp");
  }
  statistics.boundary_count = boundary_keys.size();
  statistics.fluid_count = fluid_points.size();

  // Resolved parameters: sorted by z first, so the fluid's z extent is at the ends.
  FluidExtent extent;
  extent.min_z = lattice_coordinate(unpack_lattice_key(fluid_points.front().first)[2], p.dp);
  extent.max_z = lattice_coordinate(unpack_lattice_key(fluid_points.back().first)[2], p.dp);
  try {
    resolve_parameters(p, description.speed_of_sound_given, description.fluid_height, extent,
                       statistics.fluid_count, statistics.boundary_count);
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
  // data: at 15 M particles that is most of the time and memory).
  const std::uint64_t boundary_total = boundary_keys.size();
  frame.fields.reserve(5);  // so that no field moves while a FieldFiller points into it
  FieldFiller<std::uint32_t> ids(frame, "id", 1);
  for (std::uint64_t i = 0; i < total; ++i) ids.set(i, static_cast<std::uint32_t>(i));

  FieldFiller<std::uint32_t> kinds(frame, "kind", 1);
  for (std::uint64_t i = 0; i < total; ++i)
    kinds.set(
        i, make_particle_kind(i < boundary_total ? ParticleType::boundary : ParticleType::fluid));

  FieldFiller<double> positions(frame, "position", 3);
  const auto store_position = [&](std::uint64_t particle, std::uint64_t key) {
    const LatticeIndex index = unpack_lattice_key(key);
    positions.set(3 * particle + 0, lattice_coordinate(index[0], p.dp));
    positions.set(3 * particle + 1, p.dimensions == 2 ? 0.0 : lattice_coordinate(index[1], p.dp));
    positions.set(3 * particle + 2, lattice_coordinate(index[2], p.dp));
  };
  for (std::uint64_t i = 0; i < boundary_total; ++i) store_position(i, boundary_keys[i]);
  boundary_keys = {};
  for (std::uint64_t i = 0; i < fluid_points.size(); ++i)
    store_position(boundary_total + i, fluid_points[i].first);

  FieldFiller<float> velocities(frame, "velocity", 3);  // zero-initialised: at rest

  // Density: rhop0, or hydrostatic from the top of the fluid box's own column.
  FieldFiller<float> densities(frame, "density", 1);
  for (std::uint64_t i = 0; i < total; ++i)
    densities.set(i, static_cast<float>(p.reference_density));
  for (std::uint64_t i = 0; i < fluid_points.size(); ++i) {
    const BoxDescription& box = description.boxes[fluid_shapes[fluid_points[i].second].box_index];
    if (!box.hydrostatic) continue;
    const double z = lattice_coordinate(unpack_lattice_key(fluid_points[i].first)[2], p.dp);
    densities.set(boundary_total + i, static_cast<float>(hydrostatic_density(p, box.max[2] - z)));
  }

  result.data.parameters = p;
  return result;
}

}  // namespace scree::gencase
