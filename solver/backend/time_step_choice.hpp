// The time step a backend takes: the stability constraints (stable_time_step), then DtIni at
// t = 0 and the DtMin floor (bounded_time_step), recorded in the step report. Shared by the
// OpenMP and CUDA backends.
#pragma once

#include "solver/backend/backend.hpp"
#include "solver/integrators/time_step.hpp"

namespace scree {

inline double choose_time_step(const SolverSettings& settings, const TimeStepInputs& inputs,
                               double time, StepReport& report) {
  const double stable = stable_time_step(inputs, settings.smoothing_length, settings.sound_speed,
                                         settings.cfl_number);
  report.time_step = bounded_time_step(stable, time, settings.dt_initial, settings.dt_min,
                                       report.time_step_clamped);
  return report.time_step;
}

}  // namespace scree
