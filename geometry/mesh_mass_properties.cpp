#include "geometry/mesh_mass_properties.hpp"

#include <stdexcept>
#include <string>

namespace scree::geometry {
namespace {

struct Moments {
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // ∫ r dV, r relative to the reference
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // ∫ r rᵀ dV
};

Moments tetrahedron_moments(const Mesh& mesh, const Eigen::Vector3d& reference) {
  Moments moments;
  for (const Triangle& triangle : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[triangle[0]] - reference;
    const Eigen::Vector3d b = mesh.vertices[triangle[1]] - reference;
    const Eigen::Vector3d c = mesh.vertices[triangle[2]] - reference;
    const double determinant = a.dot(b.cross(c));
    const Eigen::Vector3d sum = a + b + c;
    moments.volume += determinant / 6.0;
    moments.first += determinant / 24.0 * sum;  // volume * centroid = det/6 * sum/4
    moments.second +=
        determinant / 120.0 *
        (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  return moments;
}

}  // namespace

double mesh_volume(const Mesh& mesh) {
  return tetrahedron_moments(mesh, bounding_box(mesh).centre()).volume;
}

MassProperties mesh_mass_properties(const Mesh& mesh, double density) {
  // The bounding-box centre as reference keeps the terms small (less cancellation).
  const Eigen::Vector3d reference = bounding_box(mesh).centre();
  const Moments moments = tetrahedron_moments(mesh, reference);
  if (!(moments.volume > 0.0)) {
    throw std::invalid_argument(
        "mesh_mass_properties: the mesh encloses a non-positive volume (" +
        std::to_string(moments.volume) +
        " m^3); it must be closed and outward oriented (run repair_mesh first)");
  }
  const Eigen::Vector3d centroid = moments.first / moments.volume;
  const Eigen::Matrix3d covariance =
      moments.second - moments.volume * centroid * centroid.transpose();
  MassProperties properties;
  properties.volume = moments.volume;
  properties.mass = density * moments.volume;
  properties.centre_of_mass = reference + centroid;
  properties.inertia_about_centre =
      density * (covariance.trace() * Eigen::Matrix3d::Identity() - covariance);
  return properties;
}

}  // namespace scree::geometry
