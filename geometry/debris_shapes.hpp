// The rock shapes of a debris field: each closed mesh (a scan or a procedural rock) normalized
// once, so that a rock of any drawn size is this mesh scaled by that size.
//
// Normalization: the mesh is moved to its centre of mass and rotated onto its principal axes of
// inertia (largest extent first is not required), then scaled so that its size measure is 1:
//   * sieve size: the intermediate extent of its bounding box along the principal axes (the
//     L2 axis of field surveys, e.g. the reference curve in ../shared/reference/grain_size; the
//     square mesh a rock passes is close to it);
//   * sphere size: the equivalent-sphere diameter (6 V / pi)^(1/3).
// So a rock of size d has the volume volume_per_size_cubed d^3 and fits in a sphere of radius
// bounding_radius d about its centre of mass.
#pragma once

#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace scree::geometry {

enum class DebrisSizeMeaning { sieve, sphere };

struct DebrisShape {
  std::string name;                  ///< the scan's file, or "procedural seed N"
  Mesh mesh;                         ///< normalized: size measure 1, centre of mass at 0
  double volume_per_size_cubed = 0;  ///< the normalized mesh's volume
  double bounding_radius = 0;        ///< largest vertex distance from the origin, normalized
  /// A ball about the origin inside the rock, normalized: the smallest distance from the origin
  /// to a face's plane (at most the distance to the surface, so the ball holds no surface
  /// point), or 0 when the centre of mass lies outside the rock.
  double inner_radius = 0;
  /// The normalized mesh's extents along its principal axes, sorted (largest first).
  std::array<double, 3> extents = {0, 0, 0};
};

/// Normalizes a closed, outward-oriented mesh (see repair_mesh). Throws std::invalid_argument
/// naming `name` when its volume is not positive.
DebrisShape make_debris_shape(const Mesh& mesh, const std::string& name, DebrisSizeMeaning meaning);

/// The shape's mesh for a rock of size `size`, rotated by `rotation` and with its centre of
/// mass at `centre`: x = R (size v) + centre.
Mesh placed_debris_mesh(const DebrisShape& shape, double size, const Eigen::Quaterniond& rotation,
                        const Eigen::Vector3d& centre);

}  // namespace scree::geometry
