#include "postproc/piv_time_average.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace scree::postproc {

std::vector<InterframeInterval> interframe_intervals(const std::vector<double>& times,
                                                     double interframe_time) {
  if (!(interframe_time >= 0.0)) {
    throw std::invalid_argument("--interframe-time must be >= 0 seconds");
  }
  std::vector<InterframeInterval> intervals(times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double end = times[k] + interframe_time;
    const double slack = 1e-9 * std::max({1.0, std::abs(times[k]), std::abs(end)});
    std::size_t last = k;
    while (last + 1 < times.size() && times[last + 1] <= end + slack) ++last;
    intervals[k].first = k;
    intervals[k].last = last;
    intervals[k].complete = !times.empty() && times.back() >= end - slack;
  }
  return intervals;
}

PivField average_piv_fields(const std::vector<const PivField*>& fields) {
  if (fields.empty()) throw std::invalid_argument("average_piv_fields: no field to average");
  const PivField& first = *fields.front();
  const std::size_t windows = std::size_t(first.columns) * first.rows;
  for (const PivField* field : fields) {
    if (field->columns != first.columns || field->rows != first.rows ||
        field->velocity.size() != windows) {
      throw std::invalid_argument("average_piv_fields: the fields have different window grids");
    }
  }
  // Trapezoidal weights over the fields' times.
  const std::size_t count = fields.size();
  std::vector<double> weights(count, 1.0);
  const double span = fields.back()->time - first.time;
  if (count > 1 && span > 0.0) {
    for (std::size_t k = 0; k < count; ++k) {
      const double before = k > 0 ? fields[k]->time - fields[k - 1]->time : 0.0;
      const double after = k + 1 < count ? fields[k + 1]->time - fields[k]->time : 0.0;
      weights[k] = 0.5 * (before + after) / span;
    }
  } else {
    std::fill(weights.begin(), weights.end(), 1.0 / static_cast<double>(count));
  }

  PivField average = first;  // grid, plane and time of the first exposure
  for (std::size_t w = 0; w < windows; ++w) {
    bool valid = true;
    std::array<double, 3> velocity = {0, 0, 0};
    double fraction = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      valid = valid && fields[k]->valid[w];
      fraction += weights[k] * fields[k]->fluid_fraction[w];
      for (int axis = 0; axis < 3; ++axis)
        velocity[axis] += weights[k] * fields[k]->velocity[w][axis];
    }
    average.fluid_fraction[w] = fraction;
    average.valid[w] = valid ? 1 : 0;
    if (valid) {
      average.velocity[w] = velocity;
      average.u[w] =
          velocity[0] * first.e1[0] + velocity[1] * first.e1[1] + velocity[2] * first.e1[2];
      average.v[w] =
          velocity[0] * first.e2[0] + velocity[1] * first.e2[1] + velocity[2] * first.e2[2];
    } else {
      average.velocity[w] = {0, 0, 0};
      average.u[w] = average.v[w] = 0.0;
    }
  }
  compute_vorticity(average);
  return average;
}

}  // namespace scree::postproc
