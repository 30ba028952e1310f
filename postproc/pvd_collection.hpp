// ParaView collection files (.pvd): a list of (time, file) pairs ParaView opens as a series.
#pragma once

#include <string>
#include <vector>

namespace scree::postproc {

struct PvdEntry {
  double time = 0.0;
  std::string file;  // relative to the .pvd's folder
};

// Writes the collection atomically, entries in the given order, times with 17 digits.
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

// Reads the DataSet elements of a collection (timestep and file attributes). Returns an empty
// list when the file does not exist; throws std::runtime_error naming the file when it exists
// but is not a collection.
std::vector<PvdEntry> read_pvd(const std::string& path);

}  // namespace scree::postproc
