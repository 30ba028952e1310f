#include "geometry/primitive_meshes.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace scree::geometry {

Mesh make_icosphere(double radius, int subdivisions, const Eigen::Vector3d& centre) {
  if (radius <= 0.0 || subdivisions < 0) {
    throw std::invalid_argument("make_icosphere: radius must be > 0 and subdivisions >= 0");
  }
  const double golden = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> unit = {{-1, golden, 0},  {1, golden, 0},   {-1, -golden, 0},
                                       {1, -golden, 0},  {0, -1, golden},  {0, 1, golden},
                                       {0, -1, -golden}, {0, 1, -golden},  {golden, 0, -1},
                                       {golden, 0, 1},   {-golden, 0, -1}, {-golden, 0, 1}};
  for (Eigen::Vector3d& vertex : unit) vertex.normalize();
  std::vector<Triangle> triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                     {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                     {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                     {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      unit.push_back((unit[a] + unit[b]).normalized());
      const int index = static_cast<int>(unit.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<Triangle> refined;
    refined.reserve(triangles.size() * 4);
    for (const Triangle& t : triangles) {
      const int ab = midpoint(t[0], t[1]);
      const int bc = midpoint(t[1], t[2]);
      const int ca = midpoint(t[2], t[0]);
      refined.push_back({t[0], ab, ca});
      refined.push_back({t[1], bc, ab});
      refined.push_back({t[2], ca, bc});
      refined.push_back({ab, bc, ca});
    }
    triangles.swap(refined);
  }
  Mesh mesh;
  mesh.vertices.reserve(unit.size());
  for (const Eigen::Vector3d& vertex : unit) mesh.vertices.push_back(centre + radius * vertex);
  mesh.triangles = std::move(triangles);
  return mesh;
}

Mesh make_uv_sphere(double radius, int longitude_segments, int latitude_segments,
                    const Eigen::Vector3d& centre) {
  if (radius <= 0.0 || longitude_segments < 3 || latitude_segments < 2) {
    throw std::invalid_argument(
        "make_uv_sphere: radius must be > 0, longitude_segments >= 3, latitude_segments >= 2");
  }
  Mesh mesh;
  const int rings = latitude_segments - 1;  // rings of vertices between the poles
  mesh.vertices.reserve(2 + static_cast<std::size_t>(rings) * longitude_segments);
  mesh.vertices.push_back(centre + Eigen::Vector3d(0, 0, radius));   // north pole
  mesh.vertices.push_back(centre + Eigen::Vector3d(0, 0, -radius));  // south pole
  for (int ring = 1; ring <= rings; ++ring) {
    const double polar = M_PI * ring / latitude_segments;
    for (int segment = 0; segment < longitude_segments; ++segment) {
      const double azimuth = 2.0 * M_PI * segment / longitude_segments;
      mesh.vertices.push_back(centre + radius * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                                                std::sin(polar) * std::sin(azimuth),
                                                                std::cos(polar)));
    }
  }
  auto vertex = [&](int ring, int segment) {
    return 2 + (ring - 1) * longitude_segments + (segment % longitude_segments);
  };
  mesh.triangles.reserve(2 * static_cast<std::size_t>(longitude_segments) * rings);
  for (int segment = 0; segment < longitude_segments; ++segment) {
    mesh.triangles.push_back({0, vertex(1, segment), vertex(1, segment + 1)});
    mesh.triangles.push_back({1, vertex(rings, segment + 1), vertex(rings, segment)});
  }
  for (int ring = 1; ring < rings; ++ring) {
    for (int segment = 0; segment < longitude_segments; ++segment) {
      const int a = vertex(ring, segment), b = vertex(ring, segment + 1);
      const int c = vertex(ring + 1, segment), d = vertex(ring + 1, segment + 1);
      mesh.triangles.push_back({a, c, d});
      mesh.triangles.push_back({a, d, b});
    }
  }
  return mesh;
}

Mesh make_box(const Eigen::Vector3d& minimum, const Eigen::Vector3d& maximum) {
  if ((maximum.array() <= minimum.array()).any()) {
    throw std::invalid_argument("make_box: maximum must exceed minimum on every axis");
  }
  Mesh mesh;
  for (int corner = 0; corner < 8; ++corner) {
    mesh.vertices.emplace_back((corner & 1) ? maximum.x() : minimum.x(),
                               (corner & 2) ? maximum.y() : minimum.y(),
                               (corner & 4) ? maximum.z() : minimum.z());
  }
  // Outward-oriented (counter-clockwise seen from outside) faces.
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return mesh;
}

Mesh make_cylinder(double radius, double height, int segments, const Eigen::Vector3d& centre) {
  if (radius <= 0.0 || height <= 0.0 || segments < 3) {
    throw std::invalid_argument("make_cylinder: radius and height must be > 0, segments >= 3");
  }
  Mesh mesh;
  const double bottom = centre.z() - 0.5 * height, top = centre.z() + 0.5 * height;
  mesh.vertices.emplace_back(centre.x(), centre.y(), bottom);  // 0: bottom cap centre
  mesh.vertices.emplace_back(centre.x(), centre.y(), top);     // 1: top cap centre
  for (int segment = 0; segment < segments; ++segment) {
    const double azimuth = 2.0 * M_PI * segment / segments;
    const double x = centre.x() + radius * std::cos(azimuth);
    const double y = centre.y() + radius * std::sin(azimuth);
    mesh.vertices.emplace_back(x, y, bottom);  // 2 + 2 segment
    mesh.vertices.emplace_back(x, y, top);     // 3 + 2 segment
  }
  for (int segment = 0; segment < segments; ++segment) {
    const int next = (segment + 1) % segments;
    const int bottom_a = 2 + 2 * segment, top_a = 3 + 2 * segment;
    const int bottom_b = 2 + 2 * next, top_b = 3 + 2 * next;
    mesh.triangles.push_back({0, bottom_b, bottom_a});
    mesh.triangles.push_back({1, top_a, top_b});
    mesh.triangles.push_back({bottom_a, bottom_b, top_b});
    mesh.triangles.push_back({bottom_a, top_b, top_a});
  }
  return mesh;
}

void append_mesh(Mesh& mesh, const Mesh& other) {
  const int offset = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const Triangle& t : other.triangles) {
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
}

}  // namespace scree::geometry
