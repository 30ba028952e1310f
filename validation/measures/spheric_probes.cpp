#include "validation/measures/spheric_probes.hpp"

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
