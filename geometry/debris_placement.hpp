// Placing the rocks of a debris field without overlap: random sequential addition, largest rock
// first (the packing a region can take is larger that way), each at a rotation uniform on SO(3)
// and a centre uniform over the positions that keep its rotated bounding box inside the region.
//
// Overlap test, in two stages so that it scales to tens of thousands of rocks:
//   1. a uniform hash grid of bounding spheres (cell size: the median rock's bounding diameter;
//      a sphere is listed in every cell its box touches) gives the placed rocks that can come
//      within the clearance: |c_a - c_b| <= r_a + r_b + sqrt(3) clearance dp;
//   2. the exact test on the particle lattice (debris_rasterize.hpp): the trial rock's lattice
//      points, dilated by `clearance_points` steps along every axis (a cube), must contain no
//      point of those rocks and no blocked point (walls, other bodies, voids).
// So two rocks, and a rock and anything blocked, have at least `clearance_points` empty lattice
// layers between their particles (1: at least one dp between particle surfaces).
//
// A rock that finds no free place in `attempts` trials is left out and listed; the caller
// reports what was placed. The same seed gives the same field (random_stream.hpp).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "geometry/debris_sampling.hpp"
#include "geometry/debris_shapes.hpp"
#include "geometry/lattice.hpp"

namespace scree::geometry {

struct DebrisPlacementRequest {
  Lattice lattice;
  /// The region's bounding box (m): every rock's rotated bounding box lies inside it.
  Eigen::Vector3d region_minimum = Eigen::Vector3d::Zero();
  Eigen::Vector3d region_maximum = Eigen::Vector3d::Zero();
  /// For a region that is not a box (a mesh): whether a lattice point lies in it; every point
  /// of a rock must. Empty: the box alone.
  std::function<bool(const LatticeIndex&)> region_contains;
  /// Points no rock may come near (walls, bodies, voids); empty: none.
  std::function<bool(const LatticeIndex&)> blocked;
  int clearance_points = 1;
  int attempts = 1000;  ///< trials per rock
  std::uint64_t seed = 1;
};

struct PlacedRock {
  std::size_t drawn_index = 0;  ///< into the drawn rocks
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< of mass of the continuous rock
  std::vector<LatticeIndex> points;                  ///< its lattice points, lattice order
};

struct DebrisPlacementResult {
  std::vector<PlacedRock> rocks;       ///< in placement order (largest first)
  std::vector<std::size_t> unplaced;   ///< drawn indices left out (no free place found)
  std::vector<std::size_t> too_small;  ///< drawn indices that hold no lattice point
  std::uint64_t trials = 0;            ///< poses tried in all
  std::uint64_t exact_checks = 0;      ///< trials that needed the lattice test against rocks
};

DebrisPlacementResult place_debris(const std::vector<DebrisShape>& shapes,
                                   const std::vector<DrawnRock>& rocks,
                                   const DebrisPlacementRequest& request);

/// Every point within `steps` lattice steps of a point of `points` along each axis (a cube
/// dilation), sorted in lattice order.
std::vector<LatticeIndex> dilated_points(const std::vector<LatticeIndex>& points, int steps);

/// Lattice order: z, then y, then x ascending.
inline bool lattice_order(const LatticeIndex& a, const LatticeIndex& b) {
  if (a[2] != b[2]) return a[2] < b[2];
  if (a[1] != b[1]) return a[1] < b[1];
  return a[0] < b[0];
}

}  // namespace scree::geometry
