#include "solver/bodies/wall_normals.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace scree::bodies {

namespace {

std::int64_t cell_key(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (x & 0x1fffff) | ((y & 0x1fffff) << 21) | ((z & 0x1fffff) << 42);
}

}  // namespace

std::vector<Vector3f> compute_wall_normals(const std::vector<Vector3d>& positions, double dp,
                                           const Vector3d& domain_min, const Vector3d& domain_max,
                                           const std::array<bool, 3>& periodic) {
  const double support = 1.5 * dp;
  const double length[3] = {domain_max.x - domain_min.x, domain_max.y - domain_min.y,
                            domain_max.z - domain_min.z};
  // Cells of the support: neighbours lie in the 27 cells around a particle's own.
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells;
  const auto cell_of = [&](const Vector3d& p, std::int64_t c[3]) {
    c[0] = static_cast<std::int64_t>(std::floor((p.x - domain_min.x) / support));
    c[1] = static_cast<std::int64_t>(std::floor((p.y - domain_min.y) / support));
    c[2] = static_cast<std::int64_t>(std::floor((p.z - domain_min.z) / support));
  };
  std::int64_t cell_count[3];
  for (int axis = 0; axis < 3; ++axis)
    cell_count[axis] =
        std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(length[axis] / support)));
  for (std::uint32_t i = 0; i < positions.size(); ++i) {
    std::int64_t c[3];
    cell_of(positions[i], c);
    cells[cell_key(c[0], c[1], c[2])].push_back(i);
  }
  std::vector<Vector3f> normals(positions.size(), Vector3f{0.0f, 0.0f, 0.0f});
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(positions.size()); ++i) {
    std::int64_t c[3];
    cell_of(positions[i], c);
    Vector3d sum{0.0, 0.0, 0.0};
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          std::int64_t n[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          for (int axis = 0; axis < 3; ++axis) {
            if (periodic[axis])
              n[axis] = ((n[axis] % cell_count[axis]) + cell_count[axis]) % cell_count[axis];
          }
          const auto found = cells.find(cell_key(n[0], n[1], n[2]));
          if (found == cells.end()) continue;
          for (const std::uint32_t k : found->second) {
            if (k == static_cast<std::uint32_t>(i)) continue;
            double offset[3] = {positions[i].x - positions[k].x, positions[i].y - positions[k].y,
                                positions[i].z - positions[k].z};
            for (int axis = 0; axis < 3; ++axis) {
              if (periodic[axis])
                offset[axis] -= length[axis] * std::round(offset[axis] / length[axis]);
            }
            const double distance =
                std::sqrt(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
            if (distance >= support || distance <= 0.0) continue;
            const double weight = 1.0 - distance / support;
            sum += (weight / distance) * Vector3d{offset[0], offset[1], offset[2]};
          }
        }
    // A face particle sums about 0.49 (its neighbour below and the four diagonal ones); the
    // middle layer of a three-layer wall sums 0.
    const double magnitude = norm(sum);
    if (magnitude > 0.25) normals[i] = to_float((1.0 / magnitude) * sum);
  }
  return normals;
}

}  // namespace scree::bodies
