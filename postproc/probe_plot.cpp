#include "postproc/probe_plot.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "postproc/gnuplot_plot.hpp"
#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

void plot_probe_series(const std::string& png_path, const ProbeSeries& series,
                       const std::vector<ProbeComparison>& comparisons) {
  // The simulated series as a whitespace-separated table gnuplot reads with the records' '#'
  // and tab conventions.
  const std::string data_path = png_path + ".data";
  std::ostringstream data;
  data << "# time";
  for (const std::string& name : series.names) data << ' ' << name;
  data << '\n' << std::setprecision(9);
  for (std::size_t row = 0; row < series.time.size(); ++row) {
    data << series.time[row];
    for (double value : series.values[row]) data << ' ' << value;
    data << '\n';
  }
  io::write_file_atomically(data_path, data.str());

  struct Panel {
    std::size_t probe;
    const ProbeComparison* comparison;
  };
  std::vector<Panel> panels;
  for (std::size_t probe = 0; probe < series.names.size(); ++probe) {
    const ProbeComparison* found = nullptr;
    for (const ProbeComparison& comparison : comparisons)
      if (comparison.name == series.names[probe]) found = &comparison;
    if (found || comparisons.empty()) panels.push_back({probe, found});
  }
  const int columns = panels.size() > 4 ? 3 : (panels.size() > 1 ? 2 : 1);
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);

  std::ostringstream script;
  script << "set terminal pngcairo size " << 520 * columns << "," << 320 * rows
         << " font 'sans,9'\n"
         << "set output " << gnuplot_quoted(png_path) << "\n"
         << "set datafile commentschars '#'\n"
         << "set grid\nset key top right\nset xlabel 'time (s)'\n"
         << "set multiplot layout " << rows << "," << columns << "\n";
  for (const Panel& panel : panels) {
    const std::string& name = series.names[panel.probe];
    const bool is_gauge =
        panel.comparison ? panel.comparison->is_gauge : name.size() > 0 && name[0] == 'H';
    script << "set title " << gnuplot_quoted(name) << "\n"
           << "set ylabel " << gnuplot_quoted(is_gauge ? "water level (m)" : "pressure (Pa)")
           << "\n";
    script << "plot ";
    if (panel.comparison) {
      const double end = series.time.empty() ? 0.0 : series.time.back();
      script << "[0:" << end << "] " << gnuplot_quoted(panel.comparison->reference_source)
             << " using 1:" << panel.comparison->reference_column + 1
             << " with lines lw 1 lc rgb '#999999' title 'measured', ";
    }
    script << gnuplot_quoted(data_path) << " using 1:" << panel.probe + 2
           << " with linespoints lw 2 pt 7 ps 0.4 lc rgb '#c0392b' title 'Scree'\n";
  }
  script << "unset multiplot\n";
  run_gnuplot_with_data(script.str(), png_path, data_path);
}

}  // namespace scree::postproc
