#include "postproc/pvd_collection.hpp"

#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

namespace {

// The value of attribute `name` inside one XML element's text, or "" when absent.
std::string attribute_value(const std::string& element, const std::string& name) {
  const std::string key = name + "=\"";
  std::size_t position = 0;
  while ((position = element.find(key, position)) != std::string::npos) {
    // Make sure we matched a whole attribute name, not the tail of another one.
    if (position == 0 || element[position - 1] == ' ' || element[position - 1] == '\t' ||
        element[position - 1] == '\n') {
      const std::size_t begin = position + key.size();
      const std::size_t end = element.find('"', begin);
      if (end == std::string::npos) return "";
      return element.substr(begin, end - begin);
    }
    position += key.size();
  }
  return "";
}

}  // namespace

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::ostringstream text;
  text << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <Collection>\n";
  text << std::setprecision(17);
  for (const PvdEntry& entry : entries) {
    text << "    <DataSet timestep=\"" << entry.time << "\" group=\"\" part=\"0\" file=\""
         << entry.file << "\"/>\n";
  }
  text << "  </Collection>\n</VTKFile>\n";
  io::write_file_atomically(path, text.str());
}

std::vector<PvdEntry> read_pvd(const std::string& path) {
  std::vector<PvdEntry> entries;
  if (!std::filesystem::exists(path)) return entries;
  const std::string text = io::read_whole_file(path);
  if (text.find("type=\"Collection\"") == std::string::npos) {
    throw std::runtime_error("'" + path + "' is not a ParaView collection (.pvd) file");
  }
  std::size_t position = 0;
  while ((position = text.find("<DataSet", position)) != std::string::npos) {
    const std::size_t end = text.find('>', position);
    if (end == std::string::npos) {
      throw std::runtime_error("'" + path + "' is truncated inside a DataSet element");
    }
    const std::string element = text.substr(position, end - position);
    PvdEntry entry;
    entry.file = attribute_value(element, "file");
    const std::string time = attribute_value(element, "timestep");
    if (entry.file.empty() || time.empty()) {
      throw std::runtime_error("'" + path + "': a DataSet element lacks timestep or file");
    }
    entry.time = std::stod(time);
    entries.push_back(entry);
    position = end;
  }
  return entries;
}

}  // namespace scree::postproc
