// A warning when a mesh is implausibly large or small for the particle spacing: scan files
// carry no units, and a millimetre file read as metres is a thousand times too large.
#pragma once

#include <sstream>
#include <string>

#include "geometry/mesh.hpp"

namespace scree::geometry {

struct SizeLimits {
  double minimum_particles_across = 4.0;   ///< smallest extent / dp below this: too small
  double maximum_particles_across = 5000;  ///< largest extent / dp above this: too large
};

/// Empty when the mesh's bounding box spans between the limits in particles of `dp`;
/// otherwise a one-line warning naming the mesh, the numbers and the likely fix.
inline std::string size_warning(const BoundingBox& box, double dp, const std::string& name,
                                const std::string& unit, const SizeLimits& limits = {}) {
  const Eigen::Vector3d extent = box.extent();
  const double smallest = extent.minCoeff() / dp, largest = extent.maxCoeff() / dp;
  std::ostringstream warning;
  warning.precision(4);
  // A scale that rounds the extent to the limit (0.15 m x 0.5333 at dp 0.02 m: 3.9998 across) is
  // not a units mistake: a thousandth of slack.
  if (smallest < limits.minimum_particles_across * (1.0 - 1e-3)) {
    warning << "mesh '" << name << "' (units " << unit << ") is only " << smallest
            << " particles of dp = " << dp << " m across its smallest extent (" << extent.minCoeff()
            << " m); it needs at least " << limits.minimum_particles_across
            << ": check the units (a file in m read as mm is 1000 times too small) or reduce dp";
  } else if (largest > limits.maximum_particles_across) {
    warning << "mesh '" << name << "' (units " << unit << ") spans " << largest
            << " particles of dp = " << dp << " m (" << extent.maxCoeff()
            << " m); check the units (a file in mm read as m is 1000 times too large) or "
               "increase dp";
  }
  return warning.str();
}

}  // namespace scree::geometry
