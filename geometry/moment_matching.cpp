#include "geometry/moment_matching.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace scree::geometry {

MomentSums continuous_moment_sums(const MassProperties& continuous,
                                  const Eigen::Vector3d& reference, double dp, int dimensions) {
  const double cell = std::pow(dp, dimensions);
  const Eigen::Matrix3d central =
      0.5 * continuous.inertia_about_centre.trace() * Eigen::Matrix3d::Identity() -
      continuous.inertia_about_centre;  // C = ½ tr(I) 1 − I
  const Eigen::Vector3d offset = (continuous.centre_of_mass - reference) / dp;
  MomentSums target;
  target.count = continuous.volume / cell;
  target.first = target.count * offset;
  target.second = central / (cell * dp * dp) + target.count * offset * offset.transpose();
  return target;
}

std::vector<bool> moment_matching_toggles(const MomentSums& current, const MomentSums& target,
                                          const std::vector<Eigen::Vector3d>& candidates,
                                          const std::vector<bool>& candidate_in_body) {
  const std::size_t n = candidates.size();
  std::vector<bool> toggled(n, false);
  if (n == 0 || !(target.count > 0.0)) return toggled;
  // L² = tr(C) / V in dp², the central second moment from the target's sums.
  const Eigen::Vector3d mean = target.first / target.count;
  const double central_trace = target.second.trace() - target.count * mean.squaredNorm();
  const double l2 = std::max(central_trace / target.count, 1.0);
  const double l = std::sqrt(l2);

  double e0 = current.count - target.count;
  Eigen::Vector3d e1 = (current.first - target.first) / l;
  Eigen::Matrix3d e2 = (current.second - target.second) / l2;
  std::vector<double> constant(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double r2 = candidates[k].squaredNorm() / l2;
    constant[k] = 1.0 + r2 + r2 * r2;  // |r|²/L² + ‖r rᵀ‖²/L⁴, ‖r rᵀ‖_F = |r|²
  }
  // Each accepted toggle strictly decreases E, so the search ends; n steps bound it.
  for (std::size_t step = 0; step < n; ++step) {
    double best = 0.0;
    std::size_t best_index = n;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d& r = candidates[k];
      const double sign = (candidate_in_body[k] != toggled[k]) ? -1.0 : 1.0;
      const double gradient = e0 + e1.dot(r) / l + r.dot(e2 * r) / l2;
      const double change = 2.0 * sign * gradient + constant[k];
      if (change < best) {
        best = change;
        best_index = k;
      }
    }
    if (best_index == n) break;
    const Eigen::Vector3d& r = candidates[best_index];
    const double sign = (candidate_in_body[best_index] != toggled[best_index]) ? -1.0 : 1.0;
    e0 += sign;
    e1 += sign * r / l;
    e2 += sign * r * r.transpose() / l2;
    toggled[best_index] = !toggled[best_index];
  }
  return toggled;
}

}  // namespace scree::geometry
