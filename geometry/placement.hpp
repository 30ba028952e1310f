// Placement of a mesh in the case: scale, then rotation, then translation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/mesh.hpp"

namespace scree::geometry {

struct Placement {
  double scale = 1.0;  ///< uniform, > 0 (a negative scale would turn the mesh inside out)
  /// Rotation in degrees about the fixed x, then y, then z axes (extrinsic x-y-z, so the
  /// matrix is R = Rz * Ry * Rx), applied after scaling, about the origin.
  Eigen::Vector3d rotation_degrees = Eigen::Vector3d::Zero();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< metres, applied last
};

/// R = Rz(rz) * Ry(ry) * Rx(rx) for the placement's angles.
Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& rotation_degrees);

/// x' = R (s x) + t for one point.
Eigen::Vector3d apply_placement(const Placement& placement, const Eigen::Vector3d& point);

/// Applies the placement to every vertex. Throws std::invalid_argument when scale <= 0.
void apply_placement(const Placement& placement, Mesh& mesh);

}  // namespace scree::geometry
