#include "postproc/probe_comparison.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace scree::postproc {

namespace {

constexpr double kNotReached = std::numeric_limits<double>::quiet_NaN();

bool is_gauge_name(const ProbeDefinitions& definitions, const std::string& name) {
  for (const GaugeLine& gauge : definitions.gauges)
    if (gauge.name == name) return true;
  return false;
}

}  // namespace

std::vector<ProbeComparison> compare_probes(const ProbeSeries& series,
                                            const ProbeDefinitions& definitions,
                                            const std::vector<ReferenceRecord>& records,
                                            double impact_threshold) {
  std::vector<ProbeComparison> comparisons;
  for (std::size_t probe = 0; probe < series.names.size(); ++probe) {
    for (std::size_t r = 0; r < records.size(); ++r) {
      const ReferenceRecord& record = records[r];
      const int column = record.column_index(series.names[probe]);
      if (column <= 0) continue;
      ProbeComparison comparison;
      comparison.name = series.names[probe];
      comparison.is_gauge = is_gauge_name(definitions, comparison.name);
      comparison.reference_source = record.source;
      comparison.reference_column = column;
      comparison.record = r;
      const double begin = record.time.front(), end = record.time.back();

      // Simulated side, over the frames inside the record's span.
      double error_sum = 0.0, reference_sum = 0.0;
      comparison.simulated_impact_time = kNotReached;
      comparison.simulated_peak = -std::numeric_limits<double>::max();
      double last_time = begin;
      for (std::size_t row = 0; row < series.time.size(); ++row) {
        const double t = series.time[row];
        if (t < begin || t > end) continue;
        last_time = t;
        const double simulated = series.values[row][probe];
        const double measured = record.value_at(column, t);
        error_sum += std::abs(simulated - measured);
        reference_sum += std::abs(measured);
        ++comparison.compared_samples;
        if (std::isnan(comparison.simulated_impact_time) && simulated > impact_threshold)
          comparison.simulated_impact_time = t;
        if (simulated > comparison.simulated_peak) {
          comparison.simulated_peak = simulated;
          comparison.simulated_peak_time = t;
        }
      }
      comparison.normalised_mean_absolute_error =
          reference_sum > 0.0 ? error_sum / reference_sum : kNotReached;

      // Measured side, over the same time window (up to the last frame compared).
      comparison.reference_impact_time = kNotReached;
      comparison.reference_peak = -std::numeric_limits<double>::max();
      for (std::size_t row = 0; row < record.time.size(); ++row) {
        const double t = record.time[row];
        if (t > last_time) break;
        const double measured = record.columns[column][row];
        if (std::isnan(comparison.reference_impact_time) && measured > impact_threshold)
          comparison.reference_impact_time = t;
        if (measured > comparison.reference_peak) {
          comparison.reference_peak = measured;
          comparison.reference_peak_time = t;
        }
      }
      comparisons.push_back(comparison);
      break;  // the first record naming the probe wins
    }
  }
  return comparisons;
}

std::string format_comparison_table(const std::vector<ProbeComparison>& comparisons,
                                    double impact_threshold) {
  std::ostringstream table;
  table << std::fixed;
  table << "# pressure points: impact = first time above " << impact_threshold
        << " Pa; relative errors (sim - ref) / ref\n";
  table << "probe  impact_sim(s)  impact_ref(s)  impact_err  peak_sim(Pa)  t_peak_sim(s)  "
           "peak_ref(Pa)  t_peak_ref(s)  peak_err\n";
  for (const ProbeComparison& c : comparisons) {
    if (c.is_gauge) continue;
    const double impact_error =
        (c.simulated_impact_time - c.reference_impact_time) / c.reference_impact_time;
    const double peak_error = (c.simulated_peak - c.reference_peak) / c.reference_peak;
    table << std::left << std::setw(6) << c.name << std::right << std::setprecision(4)
          << std::setw(14) << c.simulated_impact_time << std::setw(15) << c.reference_impact_time
          << std::setw(12) << impact_error << std::setprecision(1) << std::setw(14)
          << c.simulated_peak << std::setprecision(4) << std::setw(15) << c.simulated_peak_time
          << std::setprecision(1) << std::setw(14) << c.reference_peak << std::setprecision(4)
          << std::setw(15) << c.reference_peak_time << std::setw(10) << peak_error << "\n";
  }
  table << "# gauges: NMAE = sum |h_sim - h_ref| / sum |h_ref| over the frames in the record\n";
  table << "probe  NMAE     frames\n";
  for (const ProbeComparison& c : comparisons) {
    if (!c.is_gauge) continue;
    table << std::left << std::setw(6) << c.name << std::right << std::setprecision(4)
          << std::setw(7) << c.normalised_mean_absolute_error << std::setw(9) << c.compared_samples
          << "\n";
  }
  return table.str();
}

}  // namespace scree::postproc
