#include "gencase/box_shapes.hpp"

#include <sstream>

namespace scree::gencase {

namespace {

std::string describe_range(const BoxDescription& box, int axis) {
  std::ostringstream text;
  text << "xyz"[axis] << " in [" << box.min[axis] << ", " << box.max[axis] << "]";
  return text.str();
}

}  // namespace

BoxShape BoxShape::from_description(const BoxDescription& box, double dp, int dimensions) {
  // The lattice points inside [min, max]; 2D: the single y index 0.
  LatticeBox inner;
  for (int axis = 0; axis < 3; ++axis) {
    if (dimensions == 2 && axis == 1) {
      inner.axes[axis] = IndexRange{0, 0};
      continue;
    }
    inner.axes[axis] = lattice_range_inside(box.min[axis], box.max[axis], dp);
    if (inner.axes[axis].empty()) {
      std::ostringstream message;
      message << "the box holds no lattice point along " << describe_range(box, axis)
              << " (points sit at (i + 0.5) dp, dp = " << dp
              << "); make the box at least dp wide or reduce dp";
      throw GencaseError(box.location, message.str());
    }
  }

  BoxShape shape;
  const bool is_tank = box.role == ShapeRole::boundary && box.side == BoxSide::outside;
  const bool is_obstacle = box.role == ShapeRole::boundary && box.side == BoxSide::inside;
  shape.outer_ = inner;
  if (is_tank) {
    // Expand closed faces outwards; the inner box is the hollow.
    for (int axis = 0; axis < 3; ++axis) {
      if (dimensions == 2 && axis == 1) continue;
      if (!box.open_faces[face_index(axis, false)]) shape.outer_.axes[axis].first -= box.layers;
      if (!box.open_faces[face_index(axis, true)]) shape.outer_.axes[axis].last += box.layers;
    }
    shape.hollow_ = inner;
    shape.has_hollow_ = true;
  } else if (is_obstacle && !box.all_layers) {
    // Shrink closed faces inwards; what is left (if anything) is the hollow.
    LatticeBox hollow = inner;
    for (int axis = 0; axis < 3; ++axis) {
      if (dimensions == 2 && axis == 1) continue;
      if (!box.open_faces[face_index(axis, false)]) hollow.axes[axis].first += box.layers;
      if (!box.open_faces[face_index(axis, true)]) hollow.axes[axis].last -= box.layers;
    }
    if (!hollow.empty()) {
      shape.hollow_ = hollow;
      shape.has_hollow_ = true;
    }
  }

  for (int axis = 0; axis < 3; ++axis) {
    if (!index_fits_key(shape.outer_.axes[axis].first) ||
        !index_fits_key(shape.outer_.axes[axis].last)) {
      std::ostringstream message;
      message << "the box reaches lattice index beyond +-" << kLatticeIndexLimit << " along "
              << "xyz"[axis] << " (" << describe_range(box, axis) << ", dp = " << dp
              << "); use a larger dp or coordinates nearer the origin";
      throw GencaseError(box.location, message.str());
    }
  }
  if (shape.count() == 0) {
    throw GencaseError(box.location,
                       "the box places no particle (every face is open); close at least one face");
  }
  return shape;
}

}  // namespace scree::gencase
