#include "postproc/probe_sampling.hpp"

#include <cmath>

namespace scree::postproc {

double gauge_level(const KernelSampler& sampler, const GaugeLine& gauge, double default_step) {
  const double step = gauge.step > 0.0 ? gauge.step : default_step;
  const double length = gauge.z_top - gauge.z_bottom;
  const int samples = static_cast<int>(std::ceil(length / step));
  std::vector<double> height(samples + 1), fraction(samples + 1);
  for (int s = 0; s <= samples; ++s) {
    height[s] = std::min(length, s * step);
    fraction[s] = sampler.filled_fraction({gauge.x, gauge.y, gauge.z_bottom + height[s]});
  }
  const double look_ahead = sampler.smoothing_length();
  int s = 0;
  while (s <= samples) {
    if (fraction[s] >= kFreeSurfaceFraction) {
      ++s;
      continue;
    }
    // A drop below 0.5 at sample s: the surface unless the line is wet again within h above
    // (the gap dynamic boundaries leave above a floor, or a bubble).
    int wet_again = -1;
    for (int t = s + 1; t <= samples && height[t] - height[s] <= look_ahead; ++t) {
      if (fraction[t] >= kFreeSurfaceFraction) {
        wet_again = t;
        break;
      }
    }
    if (wet_again < 0) {
      if (s == 0) return 0.0;  // dry
      const double crossing =
          (fraction[s - 1] - kFreeSurfaceFraction) / (fraction[s - 1] - fraction[s]);
      return height[s - 1] + crossing * (height[s] - height[s - 1]);
    }
    s = wet_again;
  }
  return length;  // overtopped
}

std::vector<double> sample_probes(const KernelSampler& sampler, const ProbeDefinitions& definitions,
                                  double default_step) {
  std::vector<double> values;
  for (const PressurePoint& point : definitions.points)
    values.push_back(sampler.sample_fluid(point.position).pressure);
  for (const GaugeLine& gauge : definitions.gauges)
    values.push_back(gauge_level(sampler, gauge, default_step));
  return values;
}

}  // namespace scree::postproc
