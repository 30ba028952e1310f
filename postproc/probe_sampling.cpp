#include "postproc/probe_sampling.hpp"

#include <cmath>

namespace scree::postproc {

double gauge_level(const KernelSampler& sampler, const GaugeLine& gauge, double default_step) {
  const double step = gauge.step > 0.0 ? gauge.step : default_step;
  const double length = gauge.z_top - gauge.z_bottom;
  const int samples = static_cast<int>(std::ceil(length / step));
  double previous_fraction = sampler.filled_fraction({gauge.x, gauge.y, gauge.z_bottom});
  if (previous_fraction < kFreeSurfaceFraction) return 0.0;
  double previous_height = 0.0;
  for (int s = 1; s <= samples; ++s) {
    const double height = std::min(length, s * step);
    const double fraction = sampler.filled_fraction({gauge.x, gauge.y, gauge.z_bottom + height});
    if (fraction < kFreeSurfaceFraction) {
      const double crossing =
          (previous_fraction - kFreeSurfaceFraction) / (previous_fraction - fraction);
      return previous_height + crossing * (height - previous_height);
    }
    previous_fraction = fraction;
    previous_height = height;
  }
  return length;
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
