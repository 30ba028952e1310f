// Mechanical energy of the fluid, E = sum_i m (|u_i|^2 / 2 + g_vec . (x_0 - x_i)) (kinetic plus
// potential energy in the case's gravity), per frame from --from seconds on (after a gravity
// ramp). With no energy input (walls at rest, no inflow) E can only decrease through viscosity
// and the numerical dissipation, so growth is an instability: energy_growth = max over frames
// of (E(t) - E(t0)) / PE(t0), PE measured from the lowest fluid particle of the first frame.
// Also the kinetic energy relative to that potential energy at the last frame and its maximum
// (a tank that should be still), and the particle count (particles removed by the solver).
#pragma once

#include "validation/measure.hpp"

namespace scree::validation {

MeasureResult measure_mechanical_energy(const MeasureRequest& request);

}  // namespace scree::validation
