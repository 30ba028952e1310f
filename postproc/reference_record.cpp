#include "postproc/reference_record.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace scree::postproc {

int ReferenceRecord::column_index(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return static_cast<int>(c);
  return -1;
}

double ReferenceRecord::value_at(int column, double t) const {
  const std::vector<double>& values = columns.at(static_cast<std::size_t>(column));
  if (time.empty()) return 0.0;
  if (t <= time.front()) return values.front();
  if (t >= time.back()) return values.back();
  const auto upper = std::upper_bound(time.begin(), time.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - time.begin());
  const double fraction = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return values[i - 1] + fraction * (values[i] - values[i - 1]);
}

ReferenceRecord read_reference_record(const std::string& path) {
  std::ifstream stream(path);
  if (!stream) throw std::runtime_error("cannot open reference record '" + path + "'");
  ReferenceRecord record;
  record.source = path;
  std::string line;
  int line_number = 0;
  while (std::getline(stream, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line[0] == '#') {
      if (!record.names.empty()) continue;  // later comments
      // Fields are separated by tabs; each field's first word is the column name.
      std::stringstream fields(line.substr(1));
      for (std::string field; std::getline(fields, field, '\t');) {
        std::istringstream words(field);
        std::string name;
        if (words >> name) record.names.push_back(name);
      }
      record.columns.resize(record.names.size());
      continue;
    }
    if (record.names.empty()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": data before the '#' header naming the columns");
    }
    std::istringstream numbers(line);
    std::vector<double> row;
    for (double value; numbers >> value;) row.push_back(value);
    if (row.size() != record.names.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " +
                               std::to_string(row.size()) + " numbers, expected " +
                               std::to_string(record.names.size()));
    }
    if (!record.time.empty() && row[0] <= record.time.back()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": time does not increase");
    }
    record.time.push_back(row[0]);
    for (std::size_t c = 0; c < row.size(); ++c) record.columns[c].push_back(row[c]);
  }
  if (record.time.empty()) throw std::runtime_error("reference record '" + path + "' has no data");
  return record;
}

}  // namespace scree::postproc
