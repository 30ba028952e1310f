// A <box> turned into a set of lattice indices (lattice.hpp): the indices in an outer box minus
// an optional hollow box. All membership tests are exact integer comparisons.
//
//   fluid / void box:           the lattice points inside [min, max]
//   boundary, side="outside":   a tank: `layers` layers of points outside the box surface on each
//                               closed face = (inner box expanded by `layers` on closed faces)
//                               minus (inner box). Open faces are not expanded.
//   boundary, side="inside":    an obstacle: `layers` layers inside the surface = (inner box)
//                               minus (inner box shrunk by `layers` on closed faces); open faces
//                               get no layer; layers="all" fills the box.
// In 2D the y axis holds the single index 0 and is never expanded or shrunk.
#pragma once

#include <cstdint>

#include "gencase/case_description.hpp"
#include "gencase/lattice.hpp"

namespace scree::gencase {

class BoxShape {
 public:
  // Throws GencaseError (naming the box) when the box holds no lattice point or lies beyond
  // the packable lattice range.
  static BoxShape from_description(const BoxDescription& box, double dp, int dimensions);

  bool contains(const LatticeIndex& index) const {
    return outer_.contains(index) && !(has_hollow_ && hollow_.contains(index));
  }

  // Calls visit(LatticeIndex) for every index of the shape in lattice order (z, y, x ascending).
  template <class Visitor>
  void for_each_index(Visitor&& visit) const;

  std::uint64_t count() const { return outer_.count() - (has_hollow_ ? hollow_.count() : 0); }
  const LatticeBox& outer() const { return outer_; }
  bool has_hollow() const { return has_hollow_; }
  const LatticeBox& hollow() const { return hollow_; }

 private:
  LatticeBox outer_;
  LatticeBox hollow_;  // inside outer_ when has_hollow_
  bool has_hollow_ = false;
};

template <class Visitor>
void BoxShape::for_each_index(Visitor&& visit) const {
  const IndexRange& xs = outer_.axes[0];
  for (std::int64_t z = outer_.axes[2].first; z <= outer_.axes[2].last; ++z) {
    for (std::int64_t y = outer_.axes[1].first; y <= outer_.axes[1].last; ++y) {
      const bool row_crosses_hollow =
          has_hollow_ && hollow_.axes[2].contains(z) && hollow_.axes[1].contains(y);
      if (!row_crosses_hollow) {
        for (std::int64_t x = xs.first; x <= xs.last; ++x) visit(LatticeIndex{x, y, z});
        continue;
      }
      // The row minus the hollow's x range: two runs.
      for (std::int64_t x = xs.first; x < hollow_.axes[0].first; ++x) visit(LatticeIndex{x, y, z});
      for (std::int64_t x = hollow_.axes[0].last + 1; x <= xs.last; ++x)
        visit(LatticeIndex{x, y, z});
    }
  }
}

}  // namespace scree::gencase
