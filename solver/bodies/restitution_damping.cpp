#include "solver/bodies/restitution_damping.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace scree::bodies {

namespace {

double impact_acceleration(double overlap, double rate, double damping_coefficient) {
  if (overlap <= 0.0) return 0.0;
  const double force =
      overlap * std::sqrt(overlap) + damping_coefficient * std::sqrt(std::sqrt(overlap)) * rate;
  return force > 0.0 ? -force : 0.0;
}

}  // namespace

double restitution_for_damping(double damping_coefficient) {
  // The undamped contact lasts 3.218 (the closed form t_c = 2.943 delta_max / v with
  // delta_max = (5/4)^{2/5}); damped ones last less.
  const double step = 1e-4;
  double overlap = 0.0;
  double rate = 1.0;
  for (int iteration = 0; iteration < 2000000; ++iteration) {
    const auto derivative = [&](double x, double v) {
      return impact_acceleration(x, v, damping_coefficient);
    };
    const double k1x = rate, k1v = derivative(overlap, rate);
    const double k2x = rate + 0.5 * step * k1v, k2v = derivative(overlap + 0.5 * step * k1x, k2x);
    const double k3x = rate + 0.5 * step * k2v, k3v = derivative(overlap + 0.5 * step * k2x, k3x);
    const double k4x = rate + step * k3v, k4v = derivative(overlap + step * k3x, k4x);
    const double next_overlap = overlap + step / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double next_rate = rate + step / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (next_overlap <= 0.0 && iteration > 0) {
      // Linear interpolation of the rate to the crossing.
      const double fraction = overlap / (overlap - next_overlap);
      return -(rate + fraction * (next_rate - rate));
    }
    overlap = next_overlap;
    rate = next_rate;
  }
  return 0.0;  // never came back out: fully damped
}

double damping_for_restitution(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument("restitution " + std::to_string(restitution) +
                                " is outside (0, 1]; set Restt in the materials XML to a value in "
                                "(0, 1] (1: elastic)");
  if (restitution == 1.0) return 0.0;
  double low = 0.0;    // e(low) > restitution
  double high = 20.0;  // e(high) < restitution
  if (restitution_for_damping(high) > restitution)
    throw std::invalid_argument("restitution " + std::to_string(restitution) +
                                " is below what the contact damping reaches; use Restt >= 0.05");
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double middle = 0.5 * (low + high);
    if (restitution_for_damping(middle) > restitution) {
      low = middle;
    } else {
      high = middle;
    }
    if (high - low < 1e-7) break;
  }
  return 0.5 * (low + high);
}

}  // namespace scree::bodies
