#include "gencase/lattice.hpp"

#include <cmath>

namespace scree::gencase {

IndexRange lattice_range_inside(double min, double max, double dp) {
  // (i + 0.5) dp >= min  <=>  i >= min/dp - 0.5; likewise for max.
  constexpr double tolerance = 1e-6;
  IndexRange range;
  // Clamped far outside the packable range (so the casts stay defined); callers reject
  // indices that do not fit a lattice key.
  const auto to_index = [](double value) {
    constexpr double limit = 4.0 * static_cast<double>(kLatticeIndexLimit);
    return static_cast<std::int64_t>(std::fmax(-limit, std::fmin(limit, value)));
  };
  range.first = to_index(std::ceil(min / dp - 0.5 - tolerance));
  range.last = to_index(std::floor(max / dp - 0.5 + tolerance));
  return range;
}

}  // namespace scree::gencase
