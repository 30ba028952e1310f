// Probe values of one frame: Shepard-interpolated pressure at the points and the water level on
// the gauge lines. The level is where the filled fraction (kernel sum over every particle,
// kernel_sampler.hpp) first drops below 0.5 going up from z_bottom, linearly interpolated
// between the two samples around the crossing: 0 when already below at z_bottom (dry), the
// line's length when it never drops (the gauge is overtopped).
#pragma once

#include <vector>

#include "postproc/kernel_sampler.hpp"
#include "postproc/probe_definitions.hpp"

namespace scree::postproc {

inline constexpr double kFreeSurfaceFraction = 0.5;

// Water level (m above gauge.z_bottom); `default_step` is used when gauge.step is 0.
double gauge_level(const KernelSampler& sampler, const GaugeLine& gauge, double default_step);

// Values in file order: the points' pressures (Pa), then the gauges' levels (m).
std::vector<double> sample_probes(const KernelSampler& sampler, const ProbeDefinitions& definitions,
                                  double default_step);

}  // namespace scree::postproc
