// Mass, centre of mass and inertia tensor of a rigid body: the record shared by the
// continuous (mesh) and discrete (particle) computations.
#pragma once

#include <Eigen/Core>

namespace scree::geometry {

struct MassProperties {
  double mass = 0.0;    ///< kg (or m^3 at unit density)
  double volume = 0.0;  ///< m^3
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  /// Inertia tensor about the centre of mass, I = ∫ρ (|r|² 1 − r rᵀ) dV, kg m².
  Eigen::Matrix3d inertia_about_centre = Eigen::Matrix3d::Zero();
};

/// The same body at another uniform density (mass and inertia scale, volume and centre don't).
inline MassProperties with_density(MassProperties properties, double density_ratio) {
  properties.mass *= density_ratio;
  properties.inertia_about_centre *= density_ratio;
  return properties;
}

}  // namespace scree::geometry
