#include "validation/measures/plane_particles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "solver/physics/particle_kind.hpp"

namespace scree::validation {

PlaneParticles plane_fluid_particles(const io::Frame& frame) {
  if (frame.dimensions != 2)
    throw std::runtime_error("this measure is for 2D cases (x-z plane); the frame is 3D");
  const auto kind = frame.get_field<std::uint32_t>("kind", 1);
  const auto position = frame.get_field<double>("position", 3);
  const auto velocity = frame.get_field<float>("velocity", 3);
  const auto density = frame.get_field<float>("density", 1);
  PlaneParticles particles;
  for (std::size_t i = 0; i < kind.size(); ++i) {
    if (!is_fluid(kind[i])) continue;
    particles.position.push_back({position[3 * i], position[3 * i + 2]});
    particles.velocity.push_back({velocity[3 * i], velocity[3 * i + 2]});
    particles.density.push_back(density[i]);
  }
  return particles;
}

double sum_speed_squared(const PlaneParticles& particles) {
  double sum = 0;
  for (const auto& v : particles.velocity) sum += v[0] * v[0] + v[1] * v[1];
  return sum;
}

std::vector<double> nearest_neighbour_distances(const std::vector<std::array<double, 2>>& points,
                                                double cap, const std::array<double, 2>& origin,
                                                const std::array<double, 2>& period) {
  const std::size_t n = points.size();
  std::vector<double> nearest(n, cap);
  if (n < 2) return nearest;
  // Cells of at least `cap` on each axis; a periodic axis has a whole number of them.
  std::array<double, 2> low{}, size{};
  std::array<long, 2> count{};
  for (int axis = 0; axis < 2; ++axis) {
    if (period[axis] > 0) {
      low[axis] = origin[axis];
      count[axis] = std::max(1L, static_cast<long>(std::floor(period[axis] / cap)));
      size[axis] = period[axis] / count[axis];
    } else {
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (const auto& p : points) lo = std::min(lo, p[axis]), hi = std::max(hi, p[axis]);
      low[axis] = lo;
      size[axis] = cap;
      count[axis] = static_cast<long>(std::floor((hi - lo) / cap)) + 1;
    }
  }
  const auto cell_of = [&](const std::array<double, 2>& p, int axis) {
    long c = static_cast<long>(std::floor((p[axis] - low[axis]) / size[axis]));
    if (period[axis] > 0) c = ((c % count[axis]) + count[axis]) % count[axis];
    return std::clamp(c, 0L, count[axis] - 1);
  };
  // Counting sort of the particles by cell (x fastest).
  std::vector<std::size_t> start(count[0] * count[1] + 1, 0), order(n), cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(points[i], 0) + count[0] * cell_of(points[i], 1);
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[cell[i]]++] = i;
  }
  const double cap2 = cap * cap;
  for (std::size_t i = 0; i < n; ++i) {
    const long cx = cell_of(points[i], 0), cz = cell_of(points[i], 1);
    double best = cap2;  // a short periodic axis may visit a cell twice: harmless for a minimum
    for (long dz = -1; dz <= 1; ++dz) {
      long z = cz + dz;
      if (period[1] > 0) {
        z = (z + count[1]) % count[1];
      } else if (z < 0 || z >= count[1]) {
        continue;
      }
      for (long dx = -1; dx <= 1; ++dx) {
        long x = cx + dx;
        if (period[0] > 0) {
          x = (x + count[0]) % count[0];
        } else if (x < 0 || x >= count[0]) {
          continue;
        }
        const std::size_t c = x + count[0] * z;
        for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
          const std::size_t j = order[k];
          if (j == i) continue;
          std::array<double, 2> d = {points[j][0] - points[i][0], points[j][1] - points[i][1]};
          for (int axis = 0; axis < 2; ++axis)
            if (period[axis] > 0) d[axis] -= period[axis] * std::round(d[axis] / period[axis]);
          best = std::min(best, d[0] * d[0] + d[1] * d[1]);
        }
      }
    }
    nearest[i] = std::sqrt(best);
  }
  return nearest;
}

DisorderStatistics disorder_statistics(const std::vector<double>& distances, double dp) {
  DisorderStatistics s;
  if (distances.empty()) return s;
  double sum = 0, sum2 = 0, minimum = std::numeric_limits<double>::max();
  std::size_t close = 0;
  for (double d : distances) {
    const double r = d / dp;
    sum += r;
    sum2 += r * r;
    minimum = std::min(minimum, r);
    if (r < 0.5) ++close;
  }
  const double n = static_cast<double>(distances.size());
  const double mean = sum / n;
  s.close_fraction = close / n;
  s.spread = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  s.minimum = minimum;
  return s;
}

}  // namespace scree::validation
