#include "geometry/placement.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace scree::geometry {

Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& rotation_degrees) {
  const Eigen::Vector3d radians = rotation_degrees * (M_PI / 180.0);
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(radians.z(), Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(radians.y(), Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(radians.x(), Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  return rotation;
}

Eigen::Vector3d apply_placement(const Placement& placement, const Eigen::Vector3d& point) {
  return rotation_matrix(placement.rotation_degrees) * (placement.scale * point) +
         placement.translation;
}

void apply_placement(const Placement& placement, Mesh& mesh) {
  if (!(placement.scale > 0.0) || !std::isfinite(placement.scale)) {
    throw std::invalid_argument("mesh placement: scale must be a finite number > 0, got " +
                                std::to_string(placement.scale));
  }
  const Eigen::Matrix3d rotation = rotation_matrix(placement.rotation_degrees);
  for (Eigen::Vector3d& vertex : mesh.vertices) {
    vertex = rotation * (placement.scale * vertex) + placement.translation;
  }
}

}  // namespace scree::geometry
