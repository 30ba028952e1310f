#include "postproc/particle_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace scree::postproc {

ParticleGrid::ParticleGrid(const double* positions, const std::vector<std::uint32_t>& members,
                           double cell_size)
    : cell_size_(cell_size) {
  if (!(cell_size > 0.0)) throw std::invalid_argument("particle grid: cell size must be > 0");
  if (members.empty()) return;
  std::array<double, 3> lower, upper;
  lower.fill(std::numeric_limits<double>::max());
  upper.fill(std::numeric_limits<double>::lowest());
  for (std::uint32_t index : members) {
    for (int axis = 0; axis < 3; ++axis) {
      lower[axis] = std::min(lower[axis], positions[3 * std::uint64_t(index) + axis]);
      upper[axis] = std::max(upper[axis], positions[3 * std::uint64_t(index) + axis]);
    }
  }
  // Grow the cells when a few far-flung particles would make the grid huge (at most ~2 cells
  // per member), so memory stays proportional to the particles.
  const double budget = 2.0 * static_cast<double>(members.size()) + 64.0;
  auto cells_for = [&](double size) {
    double total = 1.0;
    for (int axis = 0; axis < 3; ++axis)
      total *= std::floor((upper[axis] - lower[axis]) / size) + 1;
    return total;
  };
  while (cells_for(cell_size_) > budget) cell_size_ *= 1.5;
  origin_ = lower;
  for (int axis = 0; axis < 3; ++axis)
    cell_counts_[axis] =
        static_cast<std::int64_t>(std::floor((upper[axis] - lower[axis]) / cell_size_)) + 1;
  const std::uint64_t total_cells =
      static_cast<std::uint64_t>(cell_counts_[0] * cell_counts_[1] * cell_counts_[2]);

  // Counting sort by cell.
  std::vector<std::uint64_t> cell_of(members.size());
  cell_starts_.assign(total_cells + 1, 0);
  for (std::size_t m = 0; m < members.size(); ++m) {
    const double* point = positions + 3 * std::uint64_t(members[m]);
    std::int64_t cell[3];
    for (int axis = 0; axis < 3; ++axis) {
      cell[axis] = static_cast<std::int64_t>((point[axis] - origin_[axis]) / cell_size_);
      cell[axis] = std::min(std::max<std::int64_t>(cell[axis], 0), cell_counts_[axis] - 1);
    }
    cell_of[m] = static_cast<std::uint64_t>(
        (cell[2] * cell_counts_[1] + cell[1]) * cell_counts_[0] + cell[0]);
    ++cell_starts_[cell_of[m] + 1];
  }
  for (std::uint64_t c = 0; c < total_cells; ++c) cell_starts_[c + 1] += cell_starts_[c];
  std::vector<std::uint32_t> fill(cell_starts_.begin(), cell_starts_.end() - 1);
  sorted_.resize(members.size());
  for (std::size_t m = 0; m < members.size(); ++m) sorted_[fill[cell_of[m]]++] = members[m];
}

}  // namespace scree::postproc
