// A simulated PIV field against a measured one, over the vectors valid in both at the same
// positions (within a quarter of the smallest grid spacing; extract the simulated plane on the
// measured grid): RMSE of the vector difference sqrt(mean(du^2 + dv^2)), per-component RMSE,
// and Pearson's correlation of the components (u and v pooled).
#pragma once

#include <string>
#include <vector>

#include "postproc/piv_files.hpp"

namespace scree::postproc {

struct PivComparison {
  std::size_t matched = 0;   // positions found in both files
  std::size_t compared = 0;  // ... valid in both
  double rmse = 0.0, rmse_u = 0.0, rmse_v = 0.0;
  double correlation = 0.0;
  // The compared vectors (for the plot): position, simulated, measured.
  std::vector<double> x, y, simulated_u, simulated_v, measured_u, measured_v;
};

// Throws std::runtime_error when no position is valid in both.
PivComparison compare_piv_fields(const PivVectors& simulated, const PivVectors& measured);

// A PNG of three vector panels (simulated, measured, difference) with gnuplot.
void plot_piv_comparison(const std::string& png_path, const PivComparison& comparison);

}  // namespace scree::postproc
