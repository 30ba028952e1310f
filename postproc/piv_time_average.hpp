// PIV inter-frame averaging. A PIV vector is a particle-image displacement between two laser
// exposures dt apart divided by dt: a time average of the flow over [t, t + dt], not a snapshot.
// With `--interframe-time DT`, the field reported at frame time t is the time average of the
// per-frame window fields (piv_field.hpp) over the frames whose time lies in [t, t + DT]:
//   * velocity (3D), u and v: the trapezoidal-rule time average over those frames' times
//     (weights (t_{j+1} - t_{j-1}) / 2 inside, half intervals at both ends, normalised by
//     t_last - t_first; weight 1 when only one frame falls in the interval);
//   * fluid_fraction: the same average;
//   * valid: a window is valid only when it is valid in every frame of the interval (PIV
//     needs seeding in both exposures); invalid windows get u = v = 0 as before;
//   * vorticity: recomputed from the averaged u and v with the same stencil.
// The field keeps the time t of its first frame. Frames whose interval reaches past the last
// frame of the run (t + DT > t_last) are not averaged (their second exposure does not exist).
// The average is Eulerian (per window), not a particle-tracking displacement.
#pragma once

#include <cstddef>
#include <vector>

#include "postproc/piv_field.hpp"

namespace scree::postproc {

struct InterframeInterval {
  std::size_t first = 0, last = 0;  // frames first..last (indices into the times) are averaged
  bool complete = false;            // the run reaches t_first + DT
};

// For each frame time (ascending), the frames within [t, t + DT]; times within 1e-9 relative of
// the interval's end count as inside. Throws std::invalid_argument when DT < 0.
std::vector<InterframeInterval> interframe_intervals(const std::vector<double>& times,
                                                     double interframe_time);

// The average of `fields` (same grid, ascending times) as described above. Throws
// std::invalid_argument when the list is empty or the grids differ.
PivField average_piv_fields(const std::vector<const PivField*>& fields);

}  // namespace scree::postproc
