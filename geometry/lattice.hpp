// Scree's one global particle lattice: particle (i, j, k) sits at origin + (index + 0.5) dp.
// Fluid, walls and bodies all take their particles from this lattice, so they interleave
// without gaps or overlaps.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>

namespace scree::geometry {

using LatticeIndex = std::array<std::int64_t, 3>;

struct Lattice {
  double spacing = 0.0;                              ///< dp, metres
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< metres

  Eigen::Vector3d position(const LatticeIndex& index) const {
    return origin + spacing * Eigen::Vector3d(double(index[0]) + 0.5, double(index[1]) + 0.5,
                                              double(index[2]) + 0.5);
  }
  /// The index of the lattice cell containing `point` (the nearest particle position).
  LatticeIndex index_containing(const Eigen::Vector3d& point) const {
    const Eigen::Vector3d scaled = (point - origin) / spacing;
    return {std::int64_t(std::floor(scaled.x())), std::int64_t(std::floor(scaled.y())),
            std::int64_t(std::floor(scaled.z()))};
  }
};

}  // namespace scree::geometry
