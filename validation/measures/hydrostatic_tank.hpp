// Hydrostatic tank (Adami et al. 2012, sec. 6; ../shared/reference/fluid_tests): water at rest
// in a tank with DBC walls, gravity ramped in. Per frame after --settle seconds:
//   pressure error  max over interior probes |p_sph - rho0 g (H - z)| / (rho0 g H), with p_sph
//                   the Shepard interpolation of postproc's KernelSampler at probes 2h inside
//                   the fluid, every 0.05 m in z on the verticals x = --probe-x (comma-separated);
//   stillness       max |u| of the fluid / sqrt(g H);
//   wall gap        (mean height of the lowest fluid particle of each interior column - top of
//                   the floor's wall particles) / dp - 1: 0 when the fluid lies on the lattice
//                   spacing, > 0 for the gap DBC walls open (English et al. 2022);
//   surface drift   |H(t) - H(first settled frame)| / dp;
//   lost            fluid particles removed (frame metadata lost_total).
// H is the mean top fluid particle of the interior columns + dp/2. Options: --x-min, --x-max
// (interior columns, away from the side walls' meniscus), --floor (z of the inner floor face,
// default 0), --settle (s). Values: the worst of each over the settled frames and their values
// at the last frame.
#pragma once

#include "validation/measure.hpp"

namespace scree::validation {

MeasureResult measure_hydrostatic_tank(const MeasureRequest& request);

}  // namespace scree::validation
