#include "postproc/piv_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/physics/particle_kind.hpp"

namespace scree::postproc {

namespace {

using Vector = std::array<double, 3>;

double dot(const Vector& a, const Vector& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vector cross(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vector scaled(const Vector& a, double factor) {
  return {a[0] * factor, a[1] * factor, a[2] * factor};
}

// Cumulative distribution of the 1D Wendland C2 kernel, W(q) = 5/8 (1 - |q|/2)^3 (1 + 3|q|/2)
// on q in [-2, 2] (unit integral): F(q) = integral of W from -2 to q. With t = |q| / 2,
// integral_0^|q| W = 5/4 [ (1-(1-t)^4)/4 ... ] is expanded below as a polynomial in t.
double wendland_cumulative(double q) {
  if (q <= -2.0) return 0.0;
  if (q >= 2.0) return 1.0;
  const double t = std::abs(q) / 2.0;
  // integral_0^{2t} 5/8 (1 - s/2)^3 (1 + 3s/2) ds = 5/4 integral_0^t (1 - u)^3 (1 + 3u) du
  // (1-u)^3 (1+3u) = 1 - 6u^2 + 8u^3 - 3u^4  ->  t - 2t^3 + 2t^4 - 3t^5/5
  const double half_mass =
      1.25 * (t - 2.0 * t * t * t + 2.0 * t * t * t * t - 0.6 * t * t * t * t * t);
  return q >= 0.0 ? 0.5 + half_mass : 0.5 - half_mass;
}

}  // namespace

double smoothed_top_hat(double offset, double width, double smoothing_length) {
  return wendland_cumulative((0.5 * width - offset) / smoothing_length) -
         wendland_cumulative((-0.5 * width - offset) / smoothing_length);
}

std::array<double, 3> PivField::centre(std::uint32_t i, std::uint32_t j) const {
  const double a = x[index(i, j)], b = y[index(i, j)];
  return {origin[0] + a * e1[0] + b * e2[0], origin[1] + a * e1[1] + b * e2[1],
          origin[2] + a * e1[2] + b * e2[2]};
}

PivField extract_piv_field(const ParticleView& particles, const io::CaseParameters& parameters,
                           const PivPlane& plane, double time) {
  if (!(plane.window > 0.0)) throw std::invalid_argument("--window must be > 0");
  if (!(plane.spacing > 0.0)) throw std::invalid_argument("--spacing must be > 0");
  if (!(plane.thickness > 0.0)) throw std::invalid_argument("--thickness must be > 0");
  const double length1 = std::sqrt(dot(plane.axis1, plane.axis1));
  if (!(length1 > 0.0)) throw std::invalid_argument("--axis1 must not be zero");
  PivField field;
  field.e1 = scaled(plane.axis1, 1.0 / length1);
  // Gram-Schmidt: the field's y axis is axis2 without its component along e1.
  const Vector axis2_orthogonal = {plane.axis2[0] - dot(plane.axis2, field.e1) * field.e1[0],
                                   plane.axis2[1] - dot(plane.axis2, field.e1) * field.e1[1],
                                   plane.axis2[2] - dot(plane.axis2, field.e1) * field.e1[2]};
  const double length2 = std::sqrt(dot(axis2_orthogonal, axis2_orthogonal));
  if (!(length2 > 1e-9 * length1)) {
    throw std::invalid_argument("--axis2 must not be zero or parallel to --axis1");
  }
  field.e2 = scaled(axis2_orthogonal, 1.0 / length2);
  field.normal = cross(field.e1, field.e2);
  if (length1 < plane.window || length2 < plane.window) {
    throw std::invalid_argument("the plane (--axis1, --axis2) is smaller than one --window");
  }
  field.origin = plane.origin;
  field.window = plane.window;
  field.spacing = plane.spacing;
  field.time = time;
  field.columns =
      static_cast<std::uint32_t>(std::floor((length1 - plane.window) / plane.spacing + 1e-9)) + 1;
  field.rows =
      static_cast<std::uint32_t>(std::floor((length2 - plane.window) / plane.spacing + 1e-9)) + 1;
  const std::size_t windows = std::size_t(field.columns) * field.rows;
  field.x.resize(windows);
  field.y.resize(windows);
  for (std::uint32_t j = 0; j < field.rows; ++j)
    for (std::uint32_t i = 0; i < field.columns; ++i) {
      field.x[field.index(i, j)] = 0.5 * plane.window + i * plane.spacing;
      field.y[field.index(i, j)] = 0.5 * plane.window + j * plane.spacing;
    }

  const double h = parameters.smoothing_length;
  if (!(h > 0.0)) throw std::invalid_argument("case parameters: smoothing_length must be > 0");
  const bool two_dimensional = parameters.dimensions == 2;
  const double reach_in_plane = 0.5 * plane.window + 2.0 * h;  // where phi(s; W) > 0
  const double reach_normal = 0.5 * plane.thickness + 2.0 * h;

  std::vector<double> weight_sum(windows, 0.0);
  std::vector<Vector> momentum_sum(windows, Vector{0, 0, 0});
  std::vector<double> weights_i, weights_j;
  for (std::uint64_t k = 0; k < particles.count; ++k) {
    if (!is_fluid(particles.kind[k])) continue;
    const double* position = particles.position + 3 * k;
    const Vector offset = {position[0] - plane.origin[0], position[1] - plane.origin[1],
                           position[2] - plane.origin[2]};
    double sheet_weight = 1.0;
    if (!two_dimensional) {
      const double zeta = dot(offset, field.normal);
      if (std::abs(zeta) >= reach_normal) continue;
      sheet_weight = smoothed_top_hat(zeta, plane.thickness, h);
      if (sheet_weight <= 0.0) continue;
    }
    const double xi = dot(offset, field.e1), eta = dot(offset, field.e2);
    // Windows whose centre is within reach: W/2 + i S in (xi - reach, xi + reach).
    const double first_i = std::ceil((xi - reach_in_plane - 0.5 * plane.window) / plane.spacing);
    const double last_i = std::floor((xi + reach_in_plane - 0.5 * plane.window) / plane.spacing);
    const double first_j = std::ceil((eta - reach_in_plane - 0.5 * plane.window) / plane.spacing);
    const double last_j = std::floor((eta + reach_in_plane - 0.5 * plane.window) / plane.spacing);
    const std::int64_t i_begin = std::max<std::int64_t>(0, static_cast<std::int64_t>(first_i));
    const std::int64_t i_end =
        std::min<std::int64_t>(field.columns - 1, static_cast<std::int64_t>(last_i));
    const std::int64_t j_begin = std::max<std::int64_t>(0, static_cast<std::int64_t>(first_j));
    const std::int64_t j_end =
        std::min<std::int64_t>(field.rows - 1, static_cast<std::int64_t>(last_j));
    if (i_begin > i_end || j_begin > j_end) continue;
    const double density = particles.density ? particles.density[k] : parameters.reference_density;
    const double volume = parameters.fluid_particle_mass / density;
    weights_i.clear();
    for (std::int64_t i = i_begin; i <= i_end; ++i)
      weights_i.push_back(
          smoothed_top_hat(xi - (0.5 * plane.window + i * plane.spacing), plane.window, h));
    weights_j.clear();
    for (std::int64_t j = j_begin; j <= j_end; ++j)
      weights_j.push_back(
          smoothed_top_hat(eta - (0.5 * plane.window + j * plane.spacing), plane.window, h));
    Vector velocity = {0, 0, 0};
    if (particles.velocity)
      velocity = {particles.velocity[3 * k], particles.velocity[3 * k + 1],
                  particles.velocity[3 * k + 2]};
    for (std::int64_t j = j_begin; j <= j_end; ++j) {
      const double weight_j = volume * sheet_weight * weights_j[j - j_begin];
      for (std::int64_t i = i_begin; i <= i_end; ++i) {
        const double weight = weight_j * weights_i[i - i_begin];
        const std::size_t w =
            field.index(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
        weight_sum[w] += weight;
        momentum_sum[w][0] += weight * velocity[0];
        momentum_sum[w][1] += weight * velocity[1];
        momentum_sum[w][2] += weight * velocity[2];
      }
    }
  }

  const double window_volume =
      plane.window * plane.window * (two_dimensional ? 1.0 : plane.thickness);
  field.u.assign(windows, 0.0);
  field.v.assign(windows, 0.0);
  field.velocity.assign(windows, Vector{0, 0, 0});
  field.fluid_fraction.resize(windows);
  field.valid.assign(windows, 0);
  for (std::size_t w = 0; w < windows; ++w) {
    field.fluid_fraction[w] = weight_sum[w] / window_volume;
    if (field.fluid_fraction[w] < plane.min_fill || weight_sum[w] <= 0.0) continue;
    field.valid[w] = 1;
    field.velocity[w] = scaled(momentum_sum[w], 1.0 / weight_sum[w]);
    field.u[w] = dot(field.velocity[w], field.e1);
    field.v[w] = dot(field.velocity[w], field.e2);
  }
  compute_vorticity(field);
  return field;
}

void compute_vorticity(PivField& field) {
  const std::size_t windows = std::size_t(field.columns) * field.rows;
  field.vorticity.assign(windows, 0.0);
  field.vorticity_valid.assign(windows, 0);
  // d(values)/d(axis) at (i, j): central where both neighbours are valid, else one-sided.
  auto derivative = [&](const std::vector<double>& values, std::uint32_t i, std::uint32_t j,
                        bool along_x, double& result) {
    const std::uint32_t count = along_x ? field.columns : field.rows;
    const std::uint32_t position = along_x ? i : j;
    auto at = [&](std::int64_t p) {
      return along_x ? field.index(static_cast<std::uint32_t>(p), j)
                     : field.index(i, static_cast<std::uint32_t>(p));
    };
    const bool has_before = position > 0 && field.valid[at(std::int64_t(position) - 1)];
    const bool has_after = position + 1 < count && field.valid[at(std::int64_t(position) + 1)];
    if (has_before && has_after) {
      result = (values[at(position + 1)] - values[at(std::int64_t(position) - 1)]) /
               (2.0 * field.spacing);
    } else if (has_after) {
      result = (values[at(position + 1)] - values[at(position)]) / field.spacing;
    } else if (has_before) {
      result = (values[at(position)] - values[at(std::int64_t(position) - 1)]) / field.spacing;
    } else {
      return false;
    }
    return true;
  };
  for (std::uint32_t j = 0; j < field.rows; ++j)
    for (std::uint32_t i = 0; i < field.columns; ++i) {
      const std::size_t w = field.index(i, j);
      if (!field.valid[w]) continue;
      double dv_dx = 0.0, du_dy = 0.0;
      if (!derivative(field.v, i, j, true, dv_dx) || !derivative(field.u, i, j, false, du_dy))
        continue;
      field.vorticity[w] = dv_dx - du_dy;
      field.vorticity_valid[w] = 1;
    }
}

}  // namespace scree::postproc
