// A uniform cell grid over a subset of particles, for "every particle within radius r of a point"
// queries (probes, PIV windows). Cells are cubes of side >= the query radius, particles are
// counting-sorted by cell, so a query visits the 27 cells around the point.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace scree::postproc {

class ParticleGrid {
 public:
  // `positions`: x y z per particle (all of them); `members`: the indices to put in the grid.
  // `cell_size` > 0 is the largest radius a query may use.
  ParticleGrid(const double* positions, const std::vector<std::uint32_t>& members,
               double cell_size);

  // Calls visit(index) for every member within `radius` (<= cell size) of `point`
  // (a superset filter: the caller tests the distance).
  template <class Visit>
  void for_each_candidate(const std::array<double, 3>& point, Visit&& visit) const {
    if (sorted_.empty()) return;
    std::array<std::int64_t, 3> centre;
    for (int axis = 0; axis < 3; ++axis)
      centre[axis] =
          static_cast<std::int64_t>(std::floor((point[axis] - origin_[axis]) / cell_size_));
    for (std::int64_t k = centre[2] - 1; k <= centre[2] + 1; ++k) {
      if (k < 0 || k >= cell_counts_[2]) continue;
      for (std::int64_t j = centre[1] - 1; j <= centre[1] + 1; ++j) {
        if (j < 0 || j >= cell_counts_[1]) continue;
        const std::int64_t i_begin = std::max<std::int64_t>(centre[0] - 1, 0);
        const std::int64_t i_end = std::min<std::int64_t>(centre[0] + 1, cell_counts_[0] - 1);
        if (i_begin > i_end) continue;
        // Cells along x are contiguous: one run of the sorted list.
        const std::uint64_t row =
            static_cast<std::uint64_t>((k * cell_counts_[1] + j) * cell_counts_[0]);
        const std::uint32_t begin = cell_starts_[row + i_begin];
        const std::uint32_t end = cell_starts_[row + i_end + 1];
        for (std::uint32_t s = begin; s < end; ++s) visit(sorted_[s]);
      }
    }
  }

  double cell_size() const { return cell_size_; }

 private:
  double cell_size_;
  std::array<double, 3> origin_ = {0, 0, 0};
  std::array<std::int64_t, 3> cell_counts_ = {0, 0, 0};
  std::vector<std::uint32_t> cell_starts_;  // cell c holds sorted_[cell_starts_[c] .. [c+1])
  std::vector<std::uint32_t> sorted_;       // member indices ordered by cell
};

}  // namespace scree::postproc
