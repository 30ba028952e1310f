// A plain indexed triangle mesh: the one mesh type exchanged between import, repair,
// voxelization and gencase. Positions are in metres once imported.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <vector>

namespace scree::geometry {

using Triangle = std::array<int, 3>;

struct BoundingBox {
  Eigen::Vector3d minimum{std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity()};
  Eigen::Vector3d maximum{-std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};

  bool empty() const { return (maximum.array() < minimum.array()).any(); }
  Eigen::Vector3d extent() const {
    return empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(maximum - minimum);
  }
  Eigen::Vector3d centre() const { return 0.5 * (minimum + maximum); }
  void include(const Eigen::Vector3d& point) {
    minimum = minimum.cwiseMin(point);
    maximum = maximum.cwiseMax(point);
  }
};

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;

  std::size_t triangle_count() const { return triangles.size(); }
  std::size_t vertex_count() const { return vertices.size(); }
};

inline BoundingBox bounding_box(const Mesh& mesh) {
  BoundingBox box;
  for (const Eigen::Vector3d& vertex : mesh.vertices) box.include(vertex);
  return box;
}

inline double surface_area(const Mesh& mesh) {
  double area = 0.0;
  for (const Triangle& triangle : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[triangle[0]];
    const Eigen::Vector3d& b = mesh.vertices[triangle[1]];
    const Eigen::Vector3d& c = mesh.vertices[triangle[2]];
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

}  // namespace scree::geometry
