// Probe series against measured records (SPHERIC test 2 style): for pressure points the impact
// time (first time above a threshold, 1 kPa by default as in the SPHERIC README) and the peak;
// for gauges the normalised mean absolute error
//   NMAE = sum_i |h_sim(t_i) - h_ref(t_i)| / sum_i |h_ref(t_i)|
// over the frames t_i inside the record's span (the record linearly interpolated at t_i).
#pragma once

#include <string>
#include <vector>

#include "postproc/probe_definitions.hpp"
#include "postproc/probe_series.hpp"
#include "postproc/reference_record.hpp"

namespace scree::postproc {

struct ProbeComparison {
  std::string name;
  bool is_gauge = false;
  std::string reference_source;
  int reference_column = -1;
  std::size_t record = 0;  // index into the records given
  // Pressure points (NaN when never reached).
  double simulated_impact_time = 0.0, reference_impact_time = 0.0;
  double simulated_peak = 0.0, simulated_peak_time = 0.0;
  double reference_peak = 0.0, reference_peak_time = 0.0;
  // Gauges.
  double normalised_mean_absolute_error = 0.0;
  std::size_t compared_samples = 0;
};

// One comparison per probe that has a column of the same name in one of the records.
std::vector<ProbeComparison> compare_probes(const ProbeSeries& series,
                                            const ProbeDefinitions& definitions,
                                            const std::vector<ReferenceRecord>& records,
                                            double impact_threshold);

// A plain-text table, one line per probe.
std::string format_comparison_table(const std::vector<ProbeComparison>& comparisons,
                                    double impact_threshold);

}  // namespace scree::postproc
