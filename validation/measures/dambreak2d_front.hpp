// 2D dam break against Martin & Moyce (1952), aspect n^2 = 2 (column a wide, 2a high):
//   surge front     Z = x_front / a          against T   = t sqrt(2 g / a)
//   residual column H / (n^2 a) at the wall  against tau = t sqrt(g / a)
// The front is the largest x among bulk fluid particles (at least two other fluid particles
// within 1.5 dp: a lone droplet ahead of the surge does not count), measured from the inner
// wall face x = 0; the column height is the highest bulk fluid particle within 2 dp of that wall,
// plus dp/2. Options: --a (column width, m), --front-reference and --height-reference (the CSVs
// of cases/dambreak2d/reference).
// Values: front_error_early / front_error_late: largest |Z_sph - Z_exp| / Z_exp for
// 0.5 <= T < 2 and 2 <= T <= 3; front_error_max over 0.5 <= T <= 3; height_error_max: largest
// |H_sph - H_exp| / H_exp over the reference points inside the run.
#pragma once

#include "validation/measure.hpp"

namespace scree::validation {

MeasureResult measure_dambreak2d_front(const MeasureRequest& request);

}  // namespace scree::validation
