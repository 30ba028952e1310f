#include "gencase/parameter_resolution.hpp"

#include <cmath>
#include <stdexcept>

namespace scree::gencase {

double gravity_magnitude(const io::CaseParameters& p) {
  return std::sqrt(p.gravity[0] * p.gravity[0] + p.gravity[1] * p.gravity[1] +
                   p.gravity[2] * p.gravity[2]);
}

void resolve_parameters(io::CaseParameters& p, bool speed_of_sound_given,
                        std::optional<double> given_fluid_height, const FluidExtent& fluid,
                        std::uint64_t fluid_count, std::uint64_t boundary_count) {
  p.smoothing_length = p.hdp * p.dp;
  p.fluid_height = given_fluid_height ? *given_fluid_height
                                      : (fluid.max_z + 0.5 * p.dp) - (fluid.min_z - 0.5 * p.dp);
  if (!speed_of_sound_given) {
    const double g = gravity_magnitude(p);
    if (!(g > 0)) {
      throw std::invalid_argument(
          "gravity is zero, so c0 = coefsound sqrt(|g| hswl) is zero; give "
          "<constants speedsound=\"...\"/>");
    }
    p.speed_of_sound = p.coefsound * std::sqrt(g * p.fluid_height);
  }
  p.eos_b = p.speed_of_sound * p.speed_of_sound * p.reference_density / p.gamma;
  const double volume = std::pow(p.dp, p.dimensions);
  p.fluid_particle_mass = p.reference_density * volume;
  p.boundary_particle_mass = p.reference_density * volume;
  p.fluid_count = fluid_count;
  p.boundary_count = boundary_count;
}

double hydrostatic_density(const io::CaseParameters& p, double depth) {
  const double pressure = p.reference_density * gravity_magnitude(p) * depth;
  return p.reference_density * std::pow(1.0 + pressure / p.eos_b, 1.0 / p.gamma);
}

double estimated_time_step(const io::CaseParameters& p) {
  return p.cfl_number * p.smoothing_length / p.speed_of_sound;
}

}  // namespace scree::gencase
