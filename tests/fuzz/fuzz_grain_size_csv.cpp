// Fuzz target: the grain-size curve CSV (size_mm,percent_finer) through parse_grain_size_csv,
// then what gencase reads off a curve (D-values, Cu, Cc, the curve truncated at D10).
#include <cmath>
#include <stdexcept>
#include <string>

#include "fuzz_targets.hpp"
#include "geometry/grain_size_curve.hpp"

namespace scree::fuzz {

int fuzz_grain_size_csv(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const geometry::GrainSizeCurve curve =
        geometry::parse_grain_size_csv(text, "fuzz/grain_size.csv");
    const geometry::GrainSizeStatistics statistics = geometry::grain_size_statistics(curve);
    if (!(statistics.d10 <= statistics.d90)) __builtin_trap();
    const double fraction = curve.fraction_finer(statistics.d50);
    if (!(fraction >= 0.0 && fraction <= 1.0)) __builtin_trap();
    (void)curve.truncated_below(statistics.d10);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace scree::fuzz
