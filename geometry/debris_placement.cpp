#include "geometry/debris_placement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "geometry/debris_rasterize.hpp"
#include "geometry/random_stream.hpp"

namespace scree::geometry {

std::vector<LatticeIndex> dilated_points(const std::vector<LatticeIndex>& points, int steps) {
  std::vector<LatticeIndex> current = points;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<LatticeIndex> grown;
    grown.reserve(current.size() * (2 * steps + 1));
    for (const LatticeIndex& point : current) {
      for (int step = -steps; step <= steps; ++step) {
        LatticeIndex moved = point;
        moved[axis] += step;
        grown.push_back(moved);
      }
    }
    std::sort(grown.begin(), grown.end(), lattice_order);
    grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
    current.swap(grown);
  }
  return current;
}

namespace {

// The bounding-sphere grid: cell -> placed rocks whose sphere's box touches it.
class SphereGrid {
 public:
  explicit SphereGrid(double cell_size) : cell_size_(cell_size) {}

  void insert(std::uint32_t rock, const Eigen::Vector3d& centre, double radius) {
    for_cells(centre, radius, [&](std::uint64_t cell) { cells_[cell].push_back(rock); });
  }
  // Calls visit(rock) once for each rock listed in a cell the sphere's box touches.
  template <class Visit>
  void query(const Eigen::Vector3d& centre, double radius, std::vector<std::uint32_t>& stamps,
             std::uint32_t stamp, Visit visit) const {
    for_cells(centre, radius, [&](std::uint64_t cell) {
      const auto found = cells_.find(cell);
      if (found == cells_.end()) return;
      for (const std::uint32_t rock : found->second) {
        if (stamps[rock] == stamp) continue;
        stamps[rock] = stamp;
        visit(rock);
      }
    });
  }

 private:
  template <class Function>
  void for_cells(const Eigen::Vector3d& centre, double radius, Function function) const {
    std::int64_t low[3], high[3];
    for (int axis = 0; axis < 3; ++axis) {
      low[axis] = static_cast<std::int64_t>(std::floor((centre[axis] - radius) / cell_size_));
      high[axis] = static_cast<std::int64_t>(std::floor((centre[axis] + radius) / cell_size_));
    }
    for (std::int64_t k = low[2]; k <= high[2]; ++k)
      for (std::int64_t j = low[1]; j <= high[1]; ++j)
        for (std::int64_t i = low[0]; i <= high[0]; ++i) function(key(i, j, k));
  }
  static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k) {
    const auto field = [](std::int64_t value) {
      return static_cast<std::uint64_t>(value + (std::int64_t{1} << 20)) & 0x1fffff;
    };
    return field(i) | (field(j) << 21) | (field(k) << 42);
  }

  double cell_size_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

struct IndexBox {
  LatticeIndex low, high;
  bool contains(const LatticeIndex& point) const {
    for (int axis = 0; axis < 3; ++axis)
      if (point[axis] < low[axis] || point[axis] > high[axis]) return false;
    return true;
  }
};

IndexBox index_box(const std::vector<LatticeIndex>& points) {
  IndexBox box{points.front(), points.front()};
  for (const LatticeIndex& point : points) {
    for (int axis = 0; axis < 3; ++axis) {
      box.low[axis] = std::min(box.low[axis], point[axis]);
      box.high[axis] = std::max(box.high[axis], point[axis]);
    }
  }
  return box;
}

}  // namespace

DebrisPlacementResult place_debris(const std::vector<DebrisShape>& shapes,
                                   const std::vector<DrawnRock>& rocks,
                                   const DebrisPlacementRequest& request) {
  DebrisPlacementResult result;
  if (rocks.empty()) return result;
  const double spacing = request.lattice.spacing;
  const double clearance_distance = std::sqrt(3.0) * request.clearance_points * spacing;
  // Largest first (ties in drawing order).
  std::vector<std::size_t> order(rocks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rocks[a].volume > rocks[b].volume; });
  std::vector<double> radii(rocks.size()), inner_radii(rocks.size());
  for (std::size_t i = 0; i < rocks.size(); ++i) {
    radii[i] = shapes[rocks[i].shape].bounding_radius * rocks[i].size;
    inner_radii[i] = shapes[rocks[i].shape].inner_radius * rocks[i].size;
  }
  std::vector<double> sorted_radii = radii;
  std::nth_element(sorted_radii.begin(), sorted_radii.begin() + sorted_radii.size() / 2,
                   sorted_radii.end());
  SphereGrid grid(
      std::max(2.0 * sorted_radii[sorted_radii.size() / 2] + clearance_distance, 2.0 * spacing));

  RandomStream random(request.seed);
  std::vector<IndexBox> boxes;
  std::vector<double> placed_radii, placed_inner_radii;
  std::vector<std::uint32_t> stamps;
  std::uint32_t stamp = 0;
  std::vector<std::uint32_t> neighbours;
  for (const std::size_t drawn : order) {
    const DrawnRock& rock = rocks[drawn];
    const DebrisShape& shape = shapes[rock.shape];
    bool placed = false, empty = false;
    for (int attempt = 0; attempt < request.attempts && !placed && !empty; ++attempt) {
      ++result.trials;
      const Eigen::Quaterniond rotation = random.rotation();
      const Eigen::Matrix3d matrix = rotation.toRotationMatrix() * rock.size;
      // The rotated rock's box about its centre, then a centre that keeps it in the region.
      Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
      for (const Eigen::Vector3d& vertex : shape.mesh.vertices) {
        const Eigen::Vector3d moved = matrix * vertex;
        low = low.cwiseMin(moved);
        high = high.cwiseMax(moved);
      }
      Eigen::Vector3d centre;
      bool fits = true;
      for (int axis = 0; axis < 3; ++axis) {
        const double from = request.region_minimum[axis] - low[axis];
        const double to = request.region_maximum[axis] - high[axis];
        fits = fits && from <= to;
        centre[axis] = random.uniform(from, to);
      }
      if (!fits) continue;
      const double radius = radii[drawn];
      neighbours.clear();
      bool certain_overlap = false;  // the inner balls intersect: no lattice test needed
      if (stamps.size() < result.rocks.size() + 1) stamps.resize(2 * result.rocks.size() + 16, 0);
      ++stamp;
      grid.query(centre, radius + clearance_distance, stamps, stamp, [&](std::uint32_t other) {
        const double reach = radius + placed_radii[other] + clearance_distance;
        const double distance_squared = (result.rocks[other].centre - centre).squaredNorm();
        if (distance_squared <= reach * reach) neighbours.push_back(other);
        const double inner = inner_radii[drawn] + placed_inner_radii[other];
        if (distance_squared < inner * inner) certain_overlap = true;
      });
      if (certain_overlap) continue;
      Mesh mesh;
      mesh.triangles = shape.mesh.triangles;
      mesh.vertices.reserve(shape.mesh.vertices.size());
      for (const Eigen::Vector3d& vertex : shape.mesh.vertices)
        mesh.vertices.push_back(matrix * vertex + centre);
      std::vector<LatticeIndex> points = lattice_points_inside_closed_mesh(mesh, request.lattice);
      if (points.empty()) {
        empty = true;  // smaller than the lattice can hold: no pose will do better, as a rule
        continue;
      }
      if (request.region_contains &&
          !std::all_of(points.begin(), points.end(), request.region_contains))
        continue;
      // Fast rejection (most failed trials in a crowded region): a point of the trial rock that
      // is itself a point of a neighbour, before the dilation that the clearance needs.
      const auto hits_neighbour = [&](const std::vector<LatticeIndex>& candidates) {
        for (const std::uint32_t neighbour : neighbours) {
          const PlacedRock& other = result.rocks[neighbour];
          const IndexBox& box = boxes[neighbour];
          for (const LatticeIndex& point : candidates) {
            if (box.contains(point) &&
                std::binary_search(other.points.begin(), other.points.end(), point, lattice_order))
              return true;
          }
        }
        return false;
      };
      if (hits_neighbour(points)) continue;
      bool free = true;
      if (!neighbours.empty() || request.blocked) {
        const std::vector<LatticeIndex> reach = dilated_points(points, request.clearance_points);
        if (request.blocked) free = std::none_of(reach.begin(), reach.end(), request.blocked);
        if (free && !neighbours.empty()) {
          ++result.exact_checks;
          free = !hits_neighbour(reach);
        }
      }
      if (!free) continue;
      PlacedRock placed_rock;
      placed_rock.drawn_index = drawn;
      placed_rock.rotation = rotation;
      placed_rock.centre = centre;
      placed_rock.points = std::move(points);
      boxes.push_back(index_box(placed_rock.points));
      placed_radii.push_back(radius);
      placed_inner_radii.push_back(inner_radii[drawn]);
      grid.insert(static_cast<std::uint32_t>(result.rocks.size()), centre, radius);
      result.rocks.push_back(std::move(placed_rock));
      placed = true;
    }
    if (empty) {
      result.too_small.push_back(drawn);
    } else if (!placed) {
      result.unplaced.push_back(drawn);
    }
  }
  return result;
}

}  // namespace scree::geometry
