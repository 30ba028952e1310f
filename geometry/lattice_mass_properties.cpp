#include "geometry/lattice_mass_properties.hpp"

#include <stdexcept>

namespace scree::geometry {

MassProperties lattice_mass_properties(const std::vector<Eigen::Vector3d>& positions,
                                       double particle_spacing, double density) {
  if (positions.empty()) {
    throw std::invalid_argument("lattice_mass_properties: the body has no particles");
  }
  if (!(particle_spacing > 0.0)) {
    throw std::invalid_argument("lattice_mass_properties: particle spacing dp must be > 0");
  }
  const double particle_volume = particle_spacing * particle_spacing * particle_spacing;
  const double particle_mass = density * particle_volume;
  const double count = static_cast<double>(positions.size());

  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& position : positions) sum += position;
  const Eigen::Vector3d centre = sum / count;

  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // Σ (r − R)(r − R)ᵀ
  for (const Eigen::Vector3d& position : positions) {
    const Eigen::Vector3d relative = position - centre;
    second.noalias() += relative * relative.transpose();
  }
  MassProperties properties;
  properties.volume = count * particle_volume;
  properties.mass = count * particle_mass;
  properties.centre_of_mass = centre;
  properties.inertia_about_centre =
      particle_mass * (second.trace() * Eigen::Matrix3d::Identity() - second);
  return properties;
}

}  // namespace scree::geometry
