#include "geometry/debris_shapes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/debris_placement.hpp"
#include "geometry/debris_rasterize.hpp"
#include "geometry/grain_size_curve.hpp"
#include "geometry/mesh_mass_properties.hpp"

namespace scree::geometry {

DebrisShape make_debris_shape(const Mesh& mesh, const std::string& name,
                              DebrisSizeMeaning meaning) {
  const MassProperties properties = mesh_mass_properties(mesh, 1.0);
  if (!(properties.volume > 0))
    throw std::invalid_argument(name + ": the rock shape encloses no volume");
  // Principal axes: eigenvectors of the inertia tensor, as a proper rotation.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(properties.inertia_about_centre);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  DebrisShape shape;
  shape.name = name;
  shape.mesh.triangles = mesh.triangles;
  shape.mesh.vertices.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& vertex : mesh.vertices)
    shape.mesh.vertices.push_back(axes.transpose() * (vertex - properties.centre_of_mass));
  const BoundingBox box = bounding_box(shape.mesh);
  std::array<double, 3> extents = {box.extent().x(), box.extent().y(), box.extent().z()};
  std::sort(extents.begin(), extents.end(), [](double a, double b) { return a > b; });
  const double measure =
      meaning == DebrisSizeMeaning::sieve
          ? extents[1]
          : portable_cube_root(6.0 * properties.volume / 3.14159265358979323846264338327950288);
  const double scale = 1.0 / measure;
  double radius = 0.0;
  for (Eigen::Vector3d& vertex : shape.mesh.vertices) {
    vertex *= scale;
    radius = std::max(radius, vertex.norm());
  }
  // The centre of mass inside? The unit lattice whose point (0, 0, 0) is the origin.
  const std::vector<LatticeIndex> inside =
      lattice_points_inside_closed_mesh(shape.mesh, Lattice{1.0, Eigen::Vector3d::Constant(-0.5)});
  if (std::binary_search(inside.begin(), inside.end(), LatticeIndex{0, 0, 0}, lattice_order)) {
    double inner = radius;
    for (const Triangle& t : shape.mesh.triangles) {
      const Eigen::Vector3d& a = shape.mesh.vertices[t[0]];
      const Eigen::Vector3d normal =
          (shape.mesh.vertices[t[1]] - a).cross(shape.mesh.vertices[t[2]] - a);
      if (normal.norm() > 0) inner = std::min(inner, std::abs(normal.dot(a)) / normal.norm());
    }
    shape.inner_radius = inner;
  }
  shape.volume_per_size_cubed = properties.volume * scale * scale * scale;
  shape.bounding_radius = radius;
  for (int axis = 0; axis < 3; ++axis) shape.extents[axis] = extents[axis] * scale;
  return shape;
}

Mesh placed_debris_mesh(const DebrisShape& shape, double size, const Eigen::Quaterniond& rotation,
                        const Eigen::Vector3d& centre) {
  const Eigen::Matrix3d matrix = rotation.toRotationMatrix() * size;
  Mesh mesh;
  mesh.triangles = shape.mesh.triangles;
  mesh.vertices.reserve(shape.mesh.vertices.size());
  for (const Eigen::Vector3d& vertex : shape.mesh.vertices)
    mesh.vertices.push_back(matrix * vertex + centre);
  return mesh;
}

}  // namespace scree::geometry
