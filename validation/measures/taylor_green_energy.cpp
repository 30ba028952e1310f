#include "validation/measures/taylor_green_energy.hpp"

#include <cmath>
#include <stdexcept>

#include "validation/frame_walk.hpp"
#include "validation/measures/plane_particles.hpp"

namespace scree::validation {

MeasureResult measure_taylor_green_energy(const MeasureRequest& request) {
  const double reynolds = request.number("re");
  const double speed = request.number("u", 1.0), side = request.number("l", 1.0);
  if (!(reynolds > 0 && speed > 0 && side > 0))
    throw std::invalid_argument("taylor_green_energy: --re, --u and --l must be positive");
  const double b = -8.0 * M_PI * M_PI * speed / (reynolds * side);  // Taylor & Green (1937)
  const io::CaseParameters& p = request.parameters;
  const double dp = p.dp;

  std::vector<std::pair<double, double>> error_series;  // (t, relative error)
  Series energy{{"t", "KE_over_KE0", "exact", "relative_error"}, {}};
  double energy0 = 0, worst = 0;
  double sum_tt = 0, sum_ty = 0, samples = 0;
  std::vector<double> last_nearest;
  for_each_frame(request.output_directory, [&](const io::Frame& frame) {
    const PlaneParticles fluid = plane_fluid_particles(frame);
    const double energy_now = sum_speed_squared(fluid);
    if (energy.rows.empty()) {
      if (!(energy_now > 0))
        throw std::runtime_error("taylor_green_energy: the first frame has no kinetic energy");
      energy0 = energy_now;
    }
    const double ratio = energy_now / energy0, exact = std::exp(2.0 * b * frame.time);
    const double error = (ratio - exact) / exact;
    energy.rows.push_back({frame.time, ratio, exact, error});
    error_series.emplace_back(frame.time, error);
    worst = std::max(worst, std::abs(error));
    if (ratio > 0) {
      sum_tt += frame.time * frame.time;
      sum_ty += frame.time * std::log(ratio);
      samples += 1;
    }
    // The particles lie in [domain_min, domain_max) on the periodic axes x and z.
    const std::array<double, 2> origin = {p.domain_min[0], p.domain_min[2]};
    const std::array<double, 2> period = {p.periodic[0] ? p.domain_max[0] - p.domain_min[0] : 0.0,
                                          p.periodic[2] ? p.domain_max[2] - p.domain_min[2] : 0.0};
    last_nearest = nearest_neighbour_distances(fluid.position, 1.5 * dp, origin, period);
  });

  MeasureResult result;
  const double end = error_series.back().first;
  const std::pair<const char*, double> checkpoints[] = {
      {"energy_error_t05", 0.5}, {"energy_error_t1", 1.0}, {"energy_error_t2", 2.0}};
  for (const auto& [name, time] : checkpoints)
    if (time <= end + 1e-9) result.add(name, std::abs(interpolate(error_series, time)));
  result.add("energy_error_max", worst);
  // ln(KE/KE0) = 2 b t through the origin: slope = sum(t y) / sum(t^2).
  if (samples > 1 && sum_tt > 0) result.add("decay_rate_error", sum_ty / sum_tt / (2.0 * b) - 1.0);
  const DisorderStatistics disorder = disorder_statistics(last_nearest, dp);
  result.add("disorder_close_fraction", disorder.close_fraction);
  result.add("disorder_spread", disorder.spread);
  result.add("disorder_min_distance", disorder.minimum);
  result.add("time_end", end);
  result.series.emplace_back("energy", energy);
  return result;
}

}  // namespace scree::validation
