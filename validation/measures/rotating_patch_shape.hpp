// Rotating square patch (Colagrossi 2005; Le Touzé, Colagrossi, Colicchio & Greco 2013, Int. J.
// Numer. Meth. Fluids 73): a free square of fluid set in rigid rotation, the test of the tensile
// instability (negative pressure inside a free surface). 2D (x-z plane).
//
// Area: a raster of square pixels of side dp/4 over the fluid's bounding box (plus 2h); a pixel
// is wet where the SPH colour function sum_b (m_b / rho_b) W(|x - x_b|, h) is at least 0.5, with
// the Wendland C2 kernel and h = dp (option --colour-h, in dp), whatever the case's kernel and h.
// On the initial lattice the colour is 1.04 inside and falls to 0.5 about dp/2 outside the last
// particle row; a single row of particles is about dp wide; a void inside the fluid wider than
// about dp leaves dry pixels: it counts as lost area. The area is normalised by its value at the
// first frame, so the raster's bias cancels.
//
// Disorder: nearest-neighbour distances (plane_particles.hpp): the fraction of particles whose
// nearest neighbour is closer than 0.5 dp (the pairing and clumping of the tensile instability).
//
// Kinetic energy: sum m |v|^2 / 2 (one mass for all), which an inviscid patch keeps and a
// dissipative scheme can only lose.
//
// Values: area_change (A/A0 - 1 at the last frame), area_change_max (max |A/A0 - 1|),
// disorder_close_fraction (last frame), disorder_close_fraction_max (every frame),
// disorder_spread (standard deviation of the nearest-neighbour distance / dp, last frame),
// energy_change (KE/KE0 - 1 at the last frame), energy_increase_max (largest rise of KE above its
// lowest earlier value, / KE0; 0 when KE never increases), time_end.
// Series "shape": t, A/A0, close fraction, KE/KE0.
#pragma once

#include "validation/measure.hpp"

namespace scree::validation {

MeasureResult measure_rotating_patch_shape(const MeasureRequest& request);

}  // namespace scree::validation
