#include "postproc/piv_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "postproc/gnuplot_plot.hpp"
#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

namespace {

// Smallest non-zero distance between distinct coordinates, the grid spacing.
double smallest_spacing(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  double spacing = 0.0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    const double gap = values[i] - values[i - 1];
    if (gap > 1e-12 * (std::abs(values[i]) + 1.0) && (spacing == 0.0 || gap < spacing))
      spacing = gap;
  }
  return spacing;
}

}  // namespace

PivComparison compare_piv_fields(const PivVectors& simulated, const PivVectors& measured) {
  double spacing = 0.0;
  for (const std::vector<double>* values : {&simulated.x, &simulated.y, &measured.x, &measured.y}) {
    const double candidate = smallest_spacing(*values);
    if (candidate > 0.0 && (spacing == 0.0 || candidate < spacing)) spacing = candidate;
  }
  if (spacing == 0.0) spacing = 1.0;  // single vectors: any tolerance will do
  const double tolerance = 0.25 * spacing;
  // Hash the measured positions on cells of the tolerance; look in the 9 cells around.
  std::map<std::pair<long long, long long>, std::vector<std::size_t>> cells;
  auto cell_of = [&](double value) {
    return static_cast<long long>(std::floor(value / tolerance));
  };
  for (std::size_t m = 0; m < measured.x.size(); ++m)
    cells[{cell_of(measured.x[m]), cell_of(measured.y[m])}].push_back(m);

  PivComparison comparison;
  double sum_du2 = 0.0, sum_dv2 = 0.0;
  std::vector<double> a, b;  // pooled components, simulated and measured
  for (std::size_t s = 0; s < simulated.x.size(); ++s) {
    const long long cx = cell_of(simulated.x[s]), cy = cell_of(simulated.y[s]);
    std::size_t best = measured.x.size();
    double best_distance = tolerance;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto found = cells.find({cx + dx, cy + dy});
        if (found == cells.end()) continue;
        for (std::size_t m : found->second) {
          const double distance =
              std::hypot(measured.x[m] - simulated.x[s], measured.y[m] - simulated.y[s]);
          if (distance < best_distance) {
            best_distance = distance;
            best = m;
          }
        }
      }
    if (best == measured.x.size()) continue;
    ++comparison.matched;
    if (!simulated.valid[s] || !measured.valid[best]) continue;
    ++comparison.compared;
    const double du = simulated.u[s] - measured.u[best], dv = simulated.v[s] - measured.v[best];
    sum_du2 += du * du;
    sum_dv2 += dv * dv;
    a.push_back(simulated.u[s]);
    a.push_back(simulated.v[s]);
    b.push_back(measured.u[best]);
    b.push_back(measured.v[best]);
    comparison.x.push_back(simulated.x[s]);
    comparison.y.push_back(simulated.y[s]);
    comparison.simulated_u.push_back(simulated.u[s]);
    comparison.simulated_v.push_back(simulated.v[s]);
    comparison.measured_u.push_back(measured.u[best]);
    comparison.measured_v.push_back(measured.v[best]);
  }
  if (comparison.compared == 0) {
    throw std::runtime_error("no vector of '" + simulated.source + "' is valid in '" +
                             measured.source + "' at the same position (" +
                             std::to_string(comparison.matched) +
                             " positions matched); extract the simulated plane on the measured "
                             "grid, and check --measured-length-scale");
  }
  const double n = static_cast<double>(comparison.compared);
  comparison.rmse_u = std::sqrt(sum_du2 / n);
  comparison.rmse_v = std::sqrt(sum_dv2 / n);
  comparison.rmse = std::sqrt((sum_du2 + sum_dv2) / n);
  double mean_a = 0.0, mean_b = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    mean_a += a[k];
    mean_b += b[k];
  }
  mean_a /= a.size();
  mean_b /= b.size();
  double covariance = 0.0, variance_a = 0.0, variance_b = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    covariance += (a[k] - mean_a) * (b[k] - mean_b);
    variance_a += (a[k] - mean_a) * (a[k] - mean_a);
    variance_b += (b[k] - mean_b) * (b[k] - mean_b);
  }
  comparison.correlation = variance_a > 0.0 && variance_b > 0.0
                               ? covariance / std::sqrt(variance_a * variance_b)
                               : (variance_a == variance_b ? 1.0 : 0.0);
  return comparison;
}

void plot_piv_comparison(const std::string& png_path, const PivComparison& comparison) {
  const std::string data_path = png_path + ".data";
  std::ostringstream data;
  data << std::setprecision(9) << "# x y u_sim v_sim u_measured v_measured\n";
  double largest = 0.0;
  for (std::size_t k = 0; k < comparison.x.size(); ++k) {
    data << comparison.x[k] << ' ' << comparison.y[k] << ' ' << comparison.simulated_u[k] << ' '
         << comparison.simulated_v[k] << ' ' << comparison.measured_u[k] << ' '
         << comparison.measured_v[k] << '\n';
    largest = std::max({largest, std::hypot(comparison.simulated_u[k], comparison.simulated_v[k]),
                        std::hypot(comparison.measured_u[k], comparison.measured_v[k])});
  }
  io::write_file_atomically(data_path, data.str());
  std::vector<double> xs = comparison.x;
  std::sort(xs.begin(), xs.end());
  double spacing = 0.0;
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (xs[i] - xs[i - 1] > 1e-12 && (spacing == 0.0 || xs[i] - xs[i - 1] < spacing))
      spacing = xs[i] - xs[i - 1];
  if (spacing == 0.0) spacing = 1.0;
  const double scale = largest > 0.0 ? 0.9 * spacing / largest : 1.0;  // longest arrow ~ spacing
  std::ostringstream script;
  script << std::setprecision(9) << "set terminal pngcairo size 1500,520 font 'sans,9'\n"
         << "set output " << gnuplot_quoted(png_path) << "\n"
         << "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nunset key\n"
         << "set multiplot layout 1,3 title "
         << gnuplot_quoted("RMSE " + std::to_string(comparison.rmse) + " m/s, correlation " +
                           std::to_string(comparison.correlation) + ", " +
                           std::to_string(comparison.compared) + " vectors")
         << "\n"
         << "s = " << scale << "\n"
         << "set title 'simulated'\nplot " << gnuplot_quoted(data_path)
         << " using 1:2:($3*s):($4*s) with vectors lc rgb '#c0392b'\n"
         << "set title 'measured'\nplot " << gnuplot_quoted(data_path)
         << " using 1:2:($5*s):($6*s) with vectors lc rgb '#2c3e50'\n"
         << "set title 'simulated - measured (same scale)'\nplot " << gnuplot_quoted(data_path)
         << " using 1:2:(($3-$5)*s):(($4-$6)*s) with vectors lc rgb '#8e44ad'\n"
         << "unset multiplot\n";
  run_gnuplot_with_data(script.str(), png_path, data_path);
}

}  // namespace scree::postproc
