// The resolved parameters of a case (what parameters.txt holds beyond the XML):
//   h      = hdp dp
//   hswl   = hswl if given, else (max z of fluid points + dp/2) - (min z of fluid points - dp/2)
//   c0     = speedsound if given, else coefsound sqrt(|g| hswl)
//   B      = c0^2 rhop0 / gamma                       (Tait, B = c0^2 rho0 / gamma)
//   mass   = rhop0 dp^dimensions, for fluid and boundary particles alike
#pragma once

#include <cstdint>
#include <optional>

#include "solver/io/case_parameters.hpp"

namespace scree::gencase {

struct FluidExtent {
  double min_z = 0.0;  // lowest fluid particle centre
  double max_z = 0.0;  // highest fluid particle centre
};

double gravity_magnitude(const io::CaseParameters& parameters);

// Fills smoothing_length, fluid_height, speed_of_sound (unless speed_of_sound_given),
// eos_b, the particle masses and the counts. dp, hdp, coefsound, rhop0, gamma, gravity are
// read from `parameters`. Throws std::invalid_argument when c0 cannot be resolved (no gravity
// and no speedsound).
void resolve_parameters(io::CaseParameters& parameters, bool speed_of_sound_given,
                        std::optional<double> given_fluid_height, const FluidExtent& fluid,
                        std::uint64_t fluid_count, std::uint64_t boundary_count);

// Tait equation of state inverted for a hydrostatic column: p = rhop0 |g| depth,
// rho = rhop0 (1 + p / B)^(1 / gamma).
double hydrostatic_density(const io::CaseParameters& parameters, double depth);

// The time step the solver starts near: CFLnumber h / c0.
double estimated_time_step(const io::CaseParameters& parameters);

}  // namespace scree::gencase
