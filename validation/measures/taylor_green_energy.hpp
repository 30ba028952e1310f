// Taylor-Green vortex (Taylor & Green 1937) in a periodic square of side L, 2D (x-z plane):
//   u = -U e^(bt) cos(2 pi x/L) sin(2 pi z/L),  w = U e^(bt) sin(2 pi x/L) cos(2 pi z/L),
//   b = -8 pi^2 / Re (with U = L = 1; in general -8 pi^2 U / (Re L)),
// so the kinetic energy decays as KE(t)/KE(0) = e^(2bt). The measure sums m |v|^2 / 2 over the
// fluid particles of every frame (all have one mass), divides by the first frame's sum and
// compares with e^(2bt). Options: --re (required), --u (1), --l (1).
// Values: energy_error_t05, energy_error_t1, energy_error_t2: |KE/KE0 - e^(2bt)| / e^(2bt) at
// t = 0.5, 1 and 2 (the relative error interpolated linearly between frames; a time past the
// last frame is left out); energy_error_max over every frame; decay_rate_error: the
// least-squares slope of ln(KE/KE0) against t over the run, divided by 2b, minus 1;
// disorder_close_fraction, disorder_spread, disorder_min_distance at the last frame
// (plane_particles.hpp: nearest-neighbour distances with the periodic images, over dp).
// Series "energy": t, KE/KE0, e^(2bt), relative error.
#pragma once

#include "validation/measure.hpp"

namespace scree::validation {

MeasureResult measure_taylor_green_energy(const MeasureRequest& request);

}  // namespace scree::validation
