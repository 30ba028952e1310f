#include <sstream>

#include "solver/io/json_text.hpp"
#include "validation/measure.hpp"

namespace scree::validation {

std::string measure_result_json(const std::string& kind, const MeasureResult& result) {
  using io::json_number;
  using io::json_string;
  std::ostringstream out;
  out << "{\n  \"kind\": " << json_string(kind) << ",\n  \"values\": {";
  for (std::size_t i = 0; i < result.values.size(); ++i)
    out << (i ? ",\n    " : "\n    ") << json_string(result.values[i].first) << ": "
        << json_number(result.values[i].second, 12);
  out << (result.values.empty() ? "" : "\n  ") << "},\n  \"series\": {";
  for (std::size_t s = 0; s < result.series.size(); ++s) {
    const Series& series = result.series[s].second;
    out << (s ? ",\n    " : "\n    ") << json_string(result.series[s].first) << ": {\"columns\": [";
    for (std::size_t c = 0; c < series.columns.size(); ++c)
      out << (c ? ", " : "") << json_string(series.columns[c]);
    out << "], \"rows\": [";
    for (std::size_t r = 0; r < series.rows.size(); ++r) {
      out << (r ? ",\n      [" : "\n      [");
      for (std::size_t c = 0; c < series.rows[r].size(); ++c)
        out << (c ? ", " : "") << json_number(series.rows[r][c], 8);
      out << "]";
    }
    out << "]}";
  }
  out << (result.series.empty() ? "" : "\n  ") << "}\n}\n";
  return out.str();
}

}  // namespace scree::validation
