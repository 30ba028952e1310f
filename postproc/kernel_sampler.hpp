// SPH interpolation at arbitrary points from the particles of one frame, with the Wendland C2
// kernel and the case's smoothing length h (support 2h):
//   kernel sum        S(x) = sum_j V_j W(x - x_j)                  (fluid fraction, ~1 inside)
//   Shepard value     f(x) = sum_j f_j V_j W(x - x_j) / S(x)        (Shepard 1968)
// with V_j = m_j / rho_j for fluid particles and V_j = dp^D for boundary and body particles.
// Pressure and velocity come from fluid particles only; the filled fraction counts every
// particle, so a gauge standing on a wall reads the water above the wall, not the wall's gap.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "postproc/particle_grid.hpp"
#include "postproc/particle_view.hpp"
#include "solver/io/case_parameters.hpp"
#include "solver/physics/kernels/wendland_c2.hpp"

namespace scree::postproc {

struct FluidSample {
  double kernel_sum = 0.0;  // sum over fluid particles of V_j W
  double pressure = 0.0;    // Shepard-normalised; 0 where no fluid particle is within 2h
  std::array<double, 3> velocity = {0, 0, 0};
  std::uint32_t neighbours = 0;
};

class KernelSampler {
 public:
  // `particles` must outlive the sampler.
  KernelSampler(const ParticleView& particles, const io::CaseParameters& parameters);

  FluidSample sample_fluid(const std::array<double, 3>& point) const;
  // sum over all particles (fluid, boundary, body) of V_j W(x - x_j).
  double filled_fraction(const std::array<double, 3>& point) const;

  double smoothing_length() const { return smoothing_length_; }

 private:
  double squared_distance(const std::array<double, 3>& point, std::uint32_t index) const;
  double kernel_value(double distance) const;

  const ParticleView& particles_;
  int dimensions_;
  double smoothing_length_;
  double normalisation_;
  double fluid_mass_;
  double solid_volume_;
  double reference_density_;
  std::unique_ptr<ParticleGrid> fluid_grid_;
  std::unique_ptr<ParticleGrid> all_grid_;
};

}  // namespace scree::postproc
