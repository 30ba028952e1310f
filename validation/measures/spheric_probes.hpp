// 3D dam break with an obstacle, SPHERIC validation test 2 (Kleefsman et al. 2005): the probe
// series of postproc (Shepard-interpolated pressure at P1..P8, water level on the gauges
// H1..H4; postproc/probe_series.hpp) against the MARIN records, compared as postproc's
// probe_comparison does (impact time = first time above --threshold Pa, default 1000; peak;
// gauge NMAE = sum |h_sim - h_ref| / sum |h_ref| over the frames).
// Options: --probes (probe file, cases/dambreak3d/probes/spheric2.txt), --records (the
// pressure and water-level record files, comma-separated; they replace the probe file's
// `reference` lines so that the records can come from elsewhere), --threshold.
// Values: p1_impact_time_error = |t_sim - t_ref| / t_ref, p1_peak_error = |peak_sim -
// peak_ref| / peak_ref, h2_nmae, h4_nmae (and h1, h3), the raw times and peaks.
#pragma once

#include "validation/measure.hpp"

namespace scree::validation {

MeasureResult measure_spheric_probes(const MeasureRequest& request);

}  // namespace scree::validation
