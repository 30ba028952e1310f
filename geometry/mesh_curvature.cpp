#include "geometry/mesh_curvature.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace scree::geometry {

double integrated_mean_curvature(const Mesh& mesh) {
  // (undirected edge key, face) for every face edge, sorted so both faces of an edge meet.
  std::vector<std::pair<std::uint64_t, int>> edge_faces;
  edge_faces.reserve(3 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = std::uint32_t(t[k]), b = std::uint32_t(t[(k + 1) % 3]);
      edge_faces.emplace_back(std::min(a, b) << 32 | std::max(a, b), int(f));
    }
  }
  std::sort(edge_faces.begin(), edge_faces.end());
  auto normal = [&](int f) {
    const Triangle& t = mesh.triangles[f];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double length = n.norm();
    return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  };
  double curvature = 0.0;
  for (std::size_t i = 0; i < edge_faces.size();) {
    std::size_t j = i;
    while (j < edge_faces.size() && edge_faces[j].first == edge_faces[i].first) ++j;
    if (j - i == 2) {
      const int first = edge_faces[i].second, second = edge_faces[i + 1].second;
      const int a = int(edge_faces[i].first >> 32), b = int(edge_faces[i].first & 0xffffffffu);
      const Eigen::Vector3d n1 = normal(first), n2 = normal(second);
      // The vertex of the second face off the edge: below the first face's plane if convex.
      const Triangle& t2 = mesh.triangles[second];
      int opposite = t2[0];
      for (int corner : t2) {
        if (corner != a && corner != b) opposite = corner;
      }
      const double height = (mesh.vertices[opposite] - mesh.vertices[a]).dot(n1);
      const double angle = std::acos(std::clamp(n1.dot(n2), -1.0, 1.0));
      const double length = (mesh.vertices[a] - mesh.vertices[b]).norm();
      curvature += 0.5 * length * (height <= 0.0 ? angle : -angle);
    }
    i = j;
  }
  return curvature;
}

}  // namespace scree::geometry
