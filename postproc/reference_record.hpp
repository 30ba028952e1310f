// A measured time series with named columns: tab- or space-separated numbers after a '#' header
// line whose fields name the columns ("Time (s)\tP1 (Pa)" -> "Time", "P1"), as the SPHERIC
// test 2 records. The first column is time.
#pragma once

#include <string>
#include <vector>

namespace scree::postproc {

struct ReferenceRecord {
  std::string source;
  std::vector<std::string> names;  // column names (first word of each header field)
  std::vector<double> time;
  std::vector<std::vector<double>> columns;  // columns[c][row], c = 0 is time

  // Index of a column by name, -1 when absent.
  int column_index(const std::string& name) const;
  // Linear interpolation of column c at time t (clamped to the record's span).
  double value_at(int column, double t) const;
};

// Throws std::runtime_error naming the file and line for a malformed record.
ReferenceRecord read_reference_record(const std::string& path);

}  // namespace scree::postproc
