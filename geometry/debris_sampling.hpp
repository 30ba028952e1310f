// Drawing the rocks of a debris field by mass from a grain-size curve (grain_size_curve.hpp).
//
// Each sieve interval (d_i, d_i+1] gets its share of the mass, (P(d_i+1) - P(d_i)) M. Rocks are
// drawn in it, each with a shape chosen uniformly among the shapes and a size from the
// interval's own distribution, until its share is met: a rock is kept when the cumulative mass
// drawn so far plus the rock stays at or below the cumulative target P(d_i+1) M; a rock that
// would overshoot is not kept, and after 16 such draws in a row the next interval begins (the
// last draws fill the gap with the interval's smaller rocks). Its target being cumulative, a
// shortfall carries over to the next interval instead of accumulating, and nothing overshoots:
// the mass below each sieve is short of its target by less than one rock of the interval
// below it, usually by a fraction of its smallest. (Keeping a rock whenever it brings the total
// closer to the target instead lets the last interval overshoot by half its largest rock, which
// shifts the whole normalized curve: measured 0.02 on a Fuller curve of 5,000 rocks.)
//
// Sizes within an interval: the curve spreads mass uniformly in log d there, so the mass
// density is proportional to 1/d; a rock's mass grows as d^3, so sizes are drawn from the count
// density proportional to d^-4 on [d_i, d_i+1], by inversion:
//   d = d_i (1 - u (1 - (d_i / d_i+1)^3))^(-1/3),  u uniform in [0, 1)
// (portable_cube_root: basic operations only, so the same seed draws the same rocks on every
// machine). Mass = density x volume_per_size_cubed x d^3.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/grain_size_curve.hpp"

namespace scree::geometry {

struct DrawnRock {
  std::uint32_t shape = 0;  ///< index into the shapes
  double size = 0;          ///< m, the curve's size measure
  double volume = 0;        ///< m^3
  double mass = 0;          ///< kg
};

struct DebrisSamplingRequest {
  GrainSizeCurve curve;                       ///< the part to draw (see truncated_below)
  double total_mass = 0;                      ///< kg
  double density = 0;                         ///< kg/m^3
  std::vector<double> volume_per_size_cubed;  ///< one per shape (DebrisShape)
  std::uint64_t seed = 1;
  std::uint64_t maximum_rocks = 5'000'000;  ///< refuse requests beyond (std::length_error)
};

/// The rocks in drawing order (sieve interval by interval, smallest first).
std::vector<DrawnRock> sample_debris_by_mass(const DebrisSamplingRequest& request);

}  // namespace scree::geometry
