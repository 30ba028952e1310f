#include "geometry/debris_rasterize.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace scree::geometry {

namespace {

struct Crossing {
  std::int64_t k, j;  // the row: z index, y index
  double x;           // where the ray crosses the surface, in lattice units
  bool operator<(const Crossing& other) const {
    if (k != other.k) return k < other.k;
    if (j != other.j) return j < other.j;
    return x < other.x;
  }
};

// The edge function of the directed edge u -> v at point p in the (y, z) plane:
// (v - u) x (p - u). Always called with u the vertex of lower index, so a shared edge gives the
// same value (bit for bit) to both triangles.
double edge_function(const Eigen::Vector2d& u, const Eigen::Vector2d& v, const Eigen::Vector2d& p) {
  return (v.x() - u.x()) * (p.y() - u.y()) - (v.y() - u.y()) * (p.x() - u.x());
}

}  // namespace

std::vector<LatticeIndex> lattice_points_inside_closed_mesh(const Mesh& mesh,
                                                            const Lattice& lattice) {
  const double spacing = lattice.spacing;
  // Vertices in lattice units, shifted so that lattice points sit at integers: q = (p - o)/dp -
  // 1/2.
  std::vector<Eigen::Vector3d> q(mesh.vertices.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = (mesh.vertices[i] - lattice.origin) / spacing - Eigen::Vector3d::Constant(0.5);

  std::vector<Crossing> crossings;
  crossings.reserve(mesh.triangles.size());
  for (const Triangle& triangle : mesh.triangles) {
    const int index[3] = {triangle[0], triangle[1], triangle[2]};
    Eigen::Vector2d p2[3];
    for (int c = 0; c < 3; ++c) p2[c] = Eigen::Vector2d(q[index[c]].y(), q[index[c]].z());
    // Edge c is opposite vertex c, from vertex c+1 to c+2 (counter-clockwise when the signed
    // area is positive). Its function is evaluated lower-index-first and negated as needed.
    const auto edge_value = [&](int c, const Eigen::Vector2d& point) {
      const int a = (c + 1) % 3, b = (c + 2) % 3;
      return index[a] < index[b] ? edge_function(p2[a], p2[b], point)
                                 : -edge_function(p2[b], p2[a], point);
    };
    const double area = edge_value(0, p2[0]);  // twice the signed projected area
    if (area == 0.0) continue;                 // edge-on: its neighbours decide the rows
    const double orientation = area > 0 ? 1.0 : -1.0;
    // The tie rule: a row exactly on edge c belongs to this triangle when the edge, traversed
    // counter-clockwise, points to -y, or along +z with no y component (an antisymmetric rule:
    // the triangle on the other side traverses it the other way).
    bool owns_edge[3];
    for (int c = 0; c < 3; ++c) {
      const int a = (c + 1) % 3, b = (c + 2) % 3;
      const Eigen::Vector2d direction = orientation * (p2[b] - p2[a]);
      owns_edge[c] = direction.x() < 0 || (direction.x() == 0 && direction.y() > 0);
    }
    const double y_low = std::min({p2[0].x(), p2[1].x(), p2[2].x()});
    const double y_high = std::max({p2[0].x(), p2[1].x(), p2[2].x()});
    const double z_low = std::min({p2[0].y(), p2[1].y(), p2[2].y()});
    const double z_high = std::max({p2[0].y(), p2[1].y(), p2[2].y()});
    for (std::int64_t k = static_cast<std::int64_t>(std::ceil(z_low));
         k <= static_cast<std::int64_t>(std::floor(z_high)); ++k) {
      for (std::int64_t j = static_cast<std::int64_t>(std::ceil(y_low));
           j <= static_cast<std::int64_t>(std::floor(y_high)); ++j) {
        const Eigen::Vector2d row(static_cast<double>(j), static_cast<double>(k));
        double weight[3];
        bool inside = true;
        for (int c = 0; c < 3 && inside; ++c) {
          weight[c] = orientation * edge_value(c, row);
          inside = weight[c] > 0 || (weight[c] == 0 && owns_edge[c]);
        }
        if (!inside) continue;
        const double total = weight[0] + weight[1] + weight[2];
        const double x = (weight[0] * q[index[0]].x() + weight[1] * q[index[1]].x() +
                          weight[2] * q[index[2]].x()) /
                         total;
        crossings.push_back({k, j, x});
      }
    }
  }
  std::sort(crossings.begin(), crossings.end());

  std::vector<LatticeIndex> points;
  for (std::size_t begin = 0; begin < crossings.size();) {
    std::size_t end = begin;
    while (end < crossings.size() && crossings[end].k == crossings[begin].k &&
           crossings[end].j == crossings[begin].j)
      ++end;
    // Pairs of crossings bound the inside intervals; an odd count means an open mesh, whose
    // last crossing is ignored rather than filling to infinity.
    for (std::size_t c = begin; c + 1 < end; c += 2) {
      const std::int64_t first = static_cast<std::int64_t>(std::floor(crossings[c].x)) + 1;
      const std::int64_t last = static_cast<std::int64_t>(std::ceil(crossings[c + 1].x)) - 1;
      for (std::int64_t i = first; i <= last; ++i)
        points.push_back({i, crossings[begin].j, crossings[begin].k});
    }
    begin = end;
  }
  return points;
}

}  // namespace scree::geometry
