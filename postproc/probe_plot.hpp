// A PNG of probe time series, one panel per probe, each against its measured record when there
// is one (panels of the compared probes only, when any are compared).
#pragma once

#include <string>
#include <vector>

#include "postproc/probe_comparison.hpp"

namespace scree::postproc {

void plot_probe_series(const std::string& png_path, const ProbeSeries& series,
                       const std::vector<ProbeComparison>& comparisons);

}  // namespace scree::postproc
