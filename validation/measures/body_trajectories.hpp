// Trajectories of the rigid bodies of a run (body_poses.csv): each body's centre sampled at
// --samples evenly spaced times from 0 to the last output, as a series (time, body, x, y, z),
// and the values each body's displacement and largest speed. The validation driver compares the
// sampled trajectories of one resolution with those of the finest one (self-convergence) or
// with a measured trajectory when a case ships one (--reference: CSV time,x,z of body 0).
// Values: displacement_<b> (m), speed_max_<b> (m/s), and with --reference
// trajectory_error = max |x_sim(t) - x_ref(t)| / max |x_ref(t) - x_ref(0)| over the record.
#pragma once

#include "validation/measure.hpp"

namespace scree::validation {

MeasureResult measure_body_trajectories(const MeasureRequest& request);

}  // namespace scree::validation
