#include "validation/measures/spheric_probes.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "postproc/probe_comparison.hpp"
#include "postproc/probe_definitions.hpp"
#include "postproc/probe_series.hpp"
#include "postproc/reference_record.hpp"

namespace scree::validation {

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

// A one-frame impact spike of a weakly-compressible run is an acoustic transient of the impact,
// shorter than the load it is compared with; averaging both signals over the same window (the
// record's README uses +-10 ms for P1; the record is sampled at about 1 kHz, the run at its
// output interval) compares the loads.
double windowed_peak(const std::vector<double>& times, const std::vector<double>& values,
                     double half_window) {
  double peak = -1e300;
  std::size_t begin = 0, end = 0;
  double sum = 0.0;
  for (std::size_t centre = 0; centre < times.size(); ++centre) {
    while (end < times.size() && times[end] <= times[centre] + half_window) sum += values[end++];
    while (times[begin] < times[centre] - half_window) sum -= values[begin++];
    peak = std::max(peak, sum / double(end - begin));
  }
  return peak;
}

MeasureResult measure_spheric_probes(const MeasureRequest& request) {
  postproc::ProbeDefinitions definitions = postproc::read_probe_definitions(request.text("probes"));
  definitions.references.clear();
  std::vector<postproc::ReferenceRecord> records;
  std::istringstream list(request.text("records"));
  for (std::string path; std::getline(list, path, ',');)
    if (!path.empty()) records.push_back(postproc::read_reference_record(path));
  if (records.empty()) throw std::invalid_argument("--records names no record file");
  const double threshold = request.number("threshold", 1000.0);

  const postproc::ProbeSeries series =
      postproc::compute_probe_series(request.output_directory, request.parameters, definitions, 1);
  if (series.time.empty())
    throw std::runtime_error("no readable frame in " + request.output_directory + "/frames");
  const auto comparisons = postproc::compare_probes(series, definitions, records, threshold);

  MeasureResult result;
  for (const auto& comparison : comparisons) {
    const std::string name = lower(comparison.name);
    if (comparison.is_gauge) {
      result.add(name + "_nmae", comparison.normalised_mean_absolute_error);
    } else {
      result.add(name + "_impact_time", comparison.simulated_impact_time);
      result.add(name + "_impact_time_reference", comparison.reference_impact_time);
      result.add(name + "_impact_time_error",
                 std::abs(comparison.simulated_impact_time - comparison.reference_impact_time) /
                     comparison.reference_impact_time);
      result.add(name + "_peak", comparison.simulated_peak);
      result.add(name + "_peak_reference", comparison.reference_peak);
      result.add(name + "_peak_error",
                 std::abs(comparison.simulated_peak - comparison.reference_peak) /
                     comparison.reference_peak);
      // Both signals averaged over the same window (--filter-window, s; default 0.02: +-10 ms).
      const double window = request.number("filter-window", 0.02);
      const auto probe = std::find(series.names.begin(), series.names.end(), comparison.name);
      const postproc::ReferenceRecord* record = nullptr;
      int column = -1;
      for (const auto& candidate : records) {
        column = candidate.column_index(comparison.name);
        if (column > 0) {
          record = &candidate;
          break;
        }
      }
      if (probe != series.names.end() && record != nullptr && window > 0.0) {
        const std::size_t index = std::size_t(probe - series.names.begin());
        std::vector<double> simulated;
        for (const auto& row : series.values) simulated.push_back(row[index]);
        const double ours = windowed_peak(series.time, simulated, 0.5 * window);
        const double theirs = windowed_peak(record->time, record->columns[column], 0.5 * window);
        result.add(name + "_peak_filtered", ours);
        result.add(name + "_peak_filtered_reference", theirs);
        result.add(name + "_peak_filtered_error", std::abs(ours - theirs) / theirs);
      }
    }
  }
  result.add("frames", double(series.time.size()));
  result.add("time_last", series.time.back());
  Series table{{"time"}, {}};
  for (const auto& name : series.names) table.columns.push_back(name);
  for (std::size_t row = 0; row < series.time.size(); ++row) {
    std::vector<double> values{series.time[row]};
    values.insert(values.end(), series.values[row].begin(), series.values[row].end());
    table.rows.push_back(values);
  }
  result.series.emplace_back("probes", table);
  return result;
}

}  // namespace scree::validation
