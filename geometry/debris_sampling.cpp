#include "geometry/debris_sampling.hpp"

#include <stdexcept>
#include <string>

#include "geometry/random_stream.hpp"

namespace scree::geometry {

namespace {
// Draws that may still fill the gap left below an interval's target by rocks too large for it
// before the next interval begins (see the header).
constexpr int kGapDraws = 16;
}  // namespace

std::vector<DrawnRock> sample_debris_by_mass(const DebrisSamplingRequest& request) {
  if (!(request.total_mass > 0) || !(request.density > 0))
    throw std::invalid_argument("debris sampling: the total mass and density must be positive");
  if (request.volume_per_size_cubed.empty())
    throw std::invalid_argument("debris sampling: no rock shapes");
  for (const double volume : request.volume_per_size_cubed)
    if (!(volume > 0)) throw std::invalid_argument("debris sampling: a shape has no volume");
  RandomStream random(request.seed);
  const std::vector<GrainSizePoint>& points = request.curve.points();
  const std::uint64_t shape_count = request.volume_per_size_cubed.size();
  std::vector<DrawnRock> rocks;
  double drawn_mass = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double low = points[i - 1].size, high = points[i].size;
    if (points[i].fraction_finer == points[i - 1].fraction_finer) continue;  // no mass here
    const double target = request.total_mass * points[i].fraction_finer;     // cumulative
    const double ratio = low / high;
    const double reach = 1.0 - ratio * ratio * ratio;  // 1 - (d_i / d_i+1)^3
    int misses = 0;  // consecutive draws that would overshoot the cumulative target
    for (;;) {
      DrawnRock rock;
      rock.shape = static_cast<std::uint32_t>(random.index(shape_count));
      const double u = random.uniform();
      rock.size = low / portable_cube_root(1.0 - u * reach);
      if (rock.size > high) rock.size = high;  // round-off at u -> 1
      rock.volume = request.volume_per_size_cubed[rock.shape] * rock.size * rock.size * rock.size;
      rock.mass = request.density * rock.volume;
      if (drawn_mass + rock.mass > target) {  // it would overshoot the cumulative target
        if (++misses >= kGapDraws) break;
        continue;
      }
      misses = 0;
      drawn_mass += rock.mass;
      rocks.push_back(rock);
      if (rocks.size() > request.maximum_rocks) {
        throw std::length_error(
            "the debris amount asks for more than " + std::to_string(request.maximum_rocks) +
            " rocks; reduce the amount or raise the smallest size (min_size_dp)");
      }
    }
  }
  return rocks;
}

}  // namespace scree::geometry
