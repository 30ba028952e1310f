// The division of the domain among ranks: slabs of whole cell layers along one axis (the longest),
// each holding about the same number of particles (docs/distributed.md). The cuts are whole
// layers of the neighbour-search grid, so a particle's owner follows from the same floor() that
// puts it in its cell.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/neighbors/cell_grid.hpp"

namespace scree::distributed {

class SlabDecomposition {
 public:
  SlabDecomposition() = default;
  // Along `axis` of `grid`, one slab per rank; call balance() before use.
  SlabDecomposition(const CellGrid& grid, int axis, int rank_count);

  // The axis of the most cell layers (ties: the lower axis).
  static int longest_axis(const CellGrid& grid);

  int axis() const { return axis_; }
  int rank_count() const { return static_cast<int>(cuts_.size()) - 1; }
  int layer_count() const { return layer_count_; }
  bool periodic() const { return periodic_; }
  // A position's coordinate on the split axis.
  double coordinate(const Vector3d& position) const { return component(position, axis_); }
  // The grid layer of a coordinate on the axis (clamped into the grid, as CellGrid::cell_of).
  int layer_of(double coordinate) const;
  // The rank whose slab holds the coordinate.
  int owner_of(double coordinate) const;
  // Slab r: layers [first_layer(r), first_layer(r + 1)).
  int first_layer(int rank) const { return cuts_[rank]; }
  double lower_bound(int rank) const;
  double upper_bound(int rank) const;
  // Whether a coordinate lies within `width` of slab r (through the periodic boundary too on a
  // periodic axis); a coordinate inside the slab also counts.
  bool within(int rank, double coordinate, double width) const;
  // Whether a coordinate in slab r is within `width` of its boundary with another slab (the only
  // particles that can be in another rank's halo).
  bool near_boundary(int rank, double coordinate, double width) const;

  // Cuts so that each slab holds about the same count of `layer_counts` (particles per layer,
  // layer_count() entries); every slab keeps at least one layer. Throws std::runtime_error when
  // there are fewer layers than ranks.
  void balance(const std::vector<std::uint64_t>& layer_counts);
  // The largest sum of `layer_counts` over one slab.
  std::uint64_t largest_part(const std::vector<std::uint64_t>& layer_counts) const;

 private:
  int axis_ = 0;
  int layer_count_ = 1;
  double origin_ = 0.0;
  double layer_size_ = 1.0;
  double inverse_layer_size_ = 1.0;
  bool periodic_ = false;
  double period_ = 0.0;
  std::vector<int> cuts_{0, 1};
};

}  // namespace scree::distributed
