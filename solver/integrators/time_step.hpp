// Variable time step from the seed's "stability constraints" (Monaghan & Kos 1999):
//   dt = C min( min_a sqrt(h / |f_a|),  h / (c0 + max_a max_b |h v_ab . r_ab / (r_ab^2 + eta^2)|) )
// The DEM contact term joins with the rigid bodies.
#pragma once

#include <cmath>

namespace scree {

struct TimeStepInputs {
  double maximum_force_per_mass = 0.0;  // max_a |f_a|, fluid particles
  double maximum_viscous_rate = 0.0;    // max_a max_b |h v_ab . r_ab / (r^2 + eta^2)|
};

inline double stable_time_step(const TimeStepInputs& inputs, double smoothing_length,
                               double sound_speed, double cfl_number) {
  const double force_step = inputs.maximum_force_per_mass > 0
                                ? std::sqrt(smoothing_length / inputs.maximum_force_per_mass)
                                : INFINITY;
  const double acoustic_step = smoothing_length / (sound_speed + inputs.maximum_viscous_rate);
  return cfl_number * (force_step < acoustic_step ? force_step : acoustic_step);
}

// The dt a backend uses: DtIni caps the very first step of a run (t = 0, so a restart takes the
// same steps), DtMin is the floor; `clamped` is set when the constraints asked for less than
// DtMin (also when they gave NaN).
inline double bounded_time_step(double stable_step, double time, double dt_initial, double dt_min,
                                bool& clamped) {
  double dt = stable_step;
  if (time == 0.0 && dt_initial > 0 && dt_initial < dt) dt = dt_initial;
  clamped = false;
  if (!(dt >= dt_min)) {
    dt = dt_min;
    clamped = true;
  }
  return dt;
}

}  // namespace scree
