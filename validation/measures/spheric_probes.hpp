// 3D dam break with an obstacle, SPHERIC validation test 2 (Kleefsman et al. 2005): the probe
// series of postproc (Shepard-interpolated pressure at P1..P8, water level on the gauges
// H1..H4; postproc/probe_series.hpp) against the MARIN records, compared as postproc's
// probe_comparison does (impact time = first time above --threshold Pa, default 1000; peak;
// gauge NMAE = sum |h_sim - h_ref| / sum |h_ref| over the frames).
// Options: --probes (probe file, cases/dambreak3d/probes/spheric2.txt), --records (the
// pressure and water-level record files, comma-separated; they replace the probe file's
// `reference` lines so that the records can come from elsewhere), --threshold, --filter-window
// (s, default 0.02).
// Values: p1_impact_time_error = |t_sim - t_ref| / t_ref, p1_peak_error = |peak_sim -
// peak_ref| / peak_ref, p1_peak_filtered_error (both signals' largest moving average over the
// filter window), h2_nmae, h4_nmae (and h1, h3), the raw times and peaks.
#pragma once

#include <vector>

#include "validation/measure.hpp"

namespace scree::validation {

// The largest centred moving average over [t - half_window, t + half_window] of a signal sampled
// at increasing `times`: the peak a pressure sensor of that time constant sees.
double windowed_peak(const std::vector<double>& times, const std::vector<double>& values,
                     double half_window);

MeasureResult measure_spheric_probes(const MeasureRequest& request);

}  // namespace scree::validation
