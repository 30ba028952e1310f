#include "postproc/kernel_sampler.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "solver/physics/particle_kind.hpp"

namespace scree::postproc {

KernelSampler::KernelSampler(const ParticleView& particles, const io::CaseParameters& parameters)
    : particles_(particles),
      dimensions_(parameters.dimensions),
      smoothing_length_(parameters.smoothing_length),
      fluid_mass_(parameters.fluid_particle_mass),
      solid_volume_(std::pow(parameters.dp, parameters.dimensions)),
      reference_density_(parameters.reference_density) {
  if (!(smoothing_length_ > 0.0) || !(parameters.dp > 0.0)) {
    throw std::invalid_argument("case parameters: smoothing_length and dp must be > 0");
  }
  constexpr double pi = 3.14159265358979323846;
  const double h = smoothing_length_;
  // Wendland C2 normalisation, as solver/physics/kernels/wendland_c2.hpp (in double here).
  normalisation_ = dimensions_ == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
  std::vector<std::uint32_t> fluid, all(particles.count);
  std::iota(all.begin(), all.end(), 0u);
  for (std::uint64_t i = 0; i < particles.count; ++i)
    if (is_fluid(particles.kind[i])) fluid.push_back(static_cast<std::uint32_t>(i));
  fluid_grid_ = std::make_unique<ParticleGrid>(particles.position, fluid, 2.0 * h);
  all_grid_ = std::make_unique<ParticleGrid>(particles.position, all, 2.0 * h);
}

double KernelSampler::squared_distance(const std::array<double, 3>& point,
                                       std::uint32_t index) const {
  const double* position = particles_.position + 3 * std::uint64_t(index);
  const double dx = point[0] - position[0];
  const double dy = dimensions_ == 2 ? 0.0 : point[1] - position[1];  // 2D: the x-z plane
  const double dz = point[2] - position[2];
  return dx * dx + dy * dy + dz * dz;
}

double KernelSampler::kernel_value(double distance) const {
  const double q = distance / smoothing_length_;
  if (q >= 2.0) return 0.0;
  const double w = 1.0 - 0.5 * q;
  return normalisation_ * w * w * w * w * (2.0 * q + 1.0);
}

FluidSample KernelSampler::sample_fluid(const std::array<double, 3>& query) const {
  const std::array<double, 3> point = {query[0], dimensions_ == 2 ? 0.0 : query[1], query[2]};
  FluidSample sample;
  const double support_squared = 4.0 * smoothing_length_ * smoothing_length_;
  double pressure_sum = 0.0;
  std::array<double, 3> velocity_sum = {0, 0, 0};
  fluid_grid_->for_each_candidate(point, [&](std::uint32_t index) {
    const double distance_squared = squared_distance(point, index);
    if (distance_squared >= support_squared) return;
    const double density = particles_.density ? particles_.density[index] : reference_density_;
    const double weight = fluid_mass_ / density * kernel_value(std::sqrt(distance_squared));
    sample.kernel_sum += weight;
    if (particles_.pressure) pressure_sum += weight * particles_.pressure[index];
    if (particles_.velocity)
      for (int axis = 0; axis < 3; ++axis)
        velocity_sum[axis] += weight * particles_.velocity[3 * std::uint64_t(index) + axis];
    ++sample.neighbours;
  });
  if (sample.kernel_sum > 0.0) {
    sample.pressure = pressure_sum / sample.kernel_sum;
    for (int axis = 0; axis < 3; ++axis)
      sample.velocity[axis] = velocity_sum[axis] / sample.kernel_sum;
  }
  return sample;
}

double KernelSampler::filled_fraction(const std::array<double, 3>& query) const {
  const std::array<double, 3> point = {query[0], dimensions_ == 2 ? 0.0 : query[1], query[2]};
  const double support_squared = 4.0 * smoothing_length_ * smoothing_length_;
  double sum = 0.0;
  all_grid_->for_each_candidate(point, [&](std::uint32_t index) {
    const double distance_squared = squared_distance(point, index);
    if (distance_squared >= support_squared) return;
    double volume = solid_volume_;
    if (is_fluid(particles_.kind[index])) {
      const double density = particles_.density ? particles_.density[index] : reference_density_;
      volume = fluid_mass_ / density;
    }
    sum += volume * kernel_value(std::sqrt(distance_squared));
  });
  return sum;
}

}  // namespace scree::postproc
