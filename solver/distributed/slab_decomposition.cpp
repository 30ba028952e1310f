#include "solver/distributed/slab_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace scree::distributed {

SlabDecomposition::SlabDecomposition(const CellGrid& grid, int axis, int rank_count)
    : axis_(axis),
      layer_count_(grid.counts[axis]),
      origin_(component(grid.origin, axis)),
      layer_size_(component(grid.cell_size, axis)),
      inverse_layer_size_(component(grid.inverse_cell_size, axis)),
      periodic_(grid.periodic[axis]),
      period_(component(grid.period, axis)),
      cuts_(static_cast<std::size_t>(rank_count) + 1, 0) {
  if (rank_count < 1) throw std::invalid_argument("a decomposition needs at least one rank");
  for (int r = 0; r <= rank_count; ++r)
    cuts_[r] = static_cast<int>(static_cast<long long>(layer_count_) * r / rank_count);
}

int SlabDecomposition::longest_axis(const CellGrid& grid) {
  int best = 0;
  for (int axis = 1; axis < 3; ++axis) {
    if (grid.counts[axis] > grid.counts[best]) best = axis;
  }
  return best;
}

int SlabDecomposition::layer_of(double coordinate) const {
  // The same expression as CellGrid::cell_of, so that owner and cell agree at a cut.
  return CellGrid::clamp_index(
      static_cast<int>(std::floor((coordinate - origin_) * inverse_layer_size_)), layer_count_);
}

int SlabDecomposition::owner_of(double coordinate) const {
  const int layer = layer_of(coordinate);
  // The last cut not above the layer.
  const auto slab = std::upper_bound(cuts_.begin(), cuts_.end() - 1, layer) - cuts_.begin() - 1;
  return static_cast<int>(slab);
}

double SlabDecomposition::lower_bound(int rank) const {
  return origin_ + layer_size_ * cuts_[rank];
}

double SlabDecomposition::upper_bound(int rank) const {
  return origin_ + layer_size_ * cuts_[rank + 1];
}

bool SlabDecomposition::within(int rank, double coordinate, double width) const {
  const double lower = lower_bound(rank) - width;
  const double upper = upper_bound(rank) + width;
  if (coordinate >= lower && coordinate < upper) return true;
  if (!periodic_) return false;
  return (coordinate + period_ >= lower && coordinate + period_ < upper) ||
         (coordinate - period_ >= lower && coordinate - period_ < upper);
}

bool SlabDecomposition::near_boundary(int rank, double coordinate, double width) const {
  const int last = rank_count() - 1;
  const bool lower_is_boundary = rank > 0 || periodic_;
  const bool upper_is_boundary = rank < last || periodic_;
  if (lower_is_boundary && coordinate < lower_bound(rank) + width) return true;
  if (upper_is_boundary && coordinate >= upper_bound(rank) - width) return true;
  return false;
}

void SlabDecomposition::balance(const std::vector<std::uint64_t>& layer_counts) {
  const int ranks = rank_count();
  if (layer_count_ < ranks) {
    throw std::runtime_error("the domain has " + std::to_string(layer_count_) +
                             " cell layers along its longest axis, fewer than the " +
                             std::to_string(ranks) + " ranks; run on at most " +
                             std::to_string(layer_count_) + " ranks");
  }
  if (static_cast<int>(layer_counts.size()) != layer_count_)
    throw std::invalid_argument("balance: one count per layer expected");
  std::uint64_t total = 0;
  for (const std::uint64_t count : layer_counts) total += count;
  cuts_[0] = 0;
  cuts_[ranks] = layer_count_;
  std::uint64_t cumulative = 0;
  int layer = 0;
  for (int r = 1; r < ranks; ++r) {
    // Slab r - 1 ends at the first layer where the count so far reaches r / ranks of the total,
    // leaving at least one layer to this and to every later slab.
    const long double target = static_cast<long double>(total) * r / ranks;
    const int lowest = cuts_[r - 1] + 1;
    const int highest = layer_count_ - (ranks - r);
    while (layer < highest && (layer < lowest || static_cast<long double>(cumulative) < target)) {
      cumulative += layer_counts[layer];
      ++layer;
    }
    cuts_[r] = layer;
  }
}

std::uint64_t SlabDecomposition::largest_part(
    const std::vector<std::uint64_t>& layer_counts) const {
  std::uint64_t largest = 0;
  for (int r = 0; r < rank_count(); ++r) {
    std::uint64_t part = 0;
    for (int layer = cuts_[r]; layer < cuts_[r + 1]; ++layer) part += layer_counts[layer];
    largest = std::max(largest, part);
  }
  return largest;
}

}  // namespace scree::distributed
