#include "postproc/probe_definitions.hpp"

#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "postproc/command_line.hpp"
#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

ProbeDefinitions parse_probe_definitions(const std::string& text, const std::string& source,
                                         const std::string& base_directory) {
  ProbeDefinitions definitions;
  std::set<std::string> names;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    const std::size_t comment = line.find('#');
    if (comment != std::string::npos) line.erase(comment);
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string word; words >> word;) tokens.push_back(word);
    if (tokens.empty()) continue;
    const std::string where = source + ":" + std::to_string(line_number);
    auto number = [&](std::size_t i) { return parse_number(tokens[i], where); };
    auto claim_name = [&](const std::string& name) {
      if (!names.insert(name).second)
        throw std::invalid_argument(where + ": probe name '" + name + "' is used twice");
    };
    if (tokens[0] == "point") {
      if (tokens.size() != 5) throw std::invalid_argument(where + ": expected 'point NAME x y z'");
      claim_name(tokens[1]);
      definitions.points.push_back({tokens[1], {number(2), number(3), number(4)}});
    } else if (tokens[0] == "gauge") {
      if (tokens.size() != 6 && tokens.size() != 7)
        throw std::invalid_argument(where + ": expected 'gauge NAME x y z_bottom z_top [step]'");
      claim_name(tokens[1]);
      GaugeLine gauge;
      gauge.name = tokens[1];
      gauge.x = number(2);
      gauge.y = number(3);
      gauge.z_bottom = number(4);
      gauge.z_top = number(5);
      if (tokens.size() == 7) gauge.step = number(6);
      if (!(gauge.z_top > gauge.z_bottom))
        throw std::invalid_argument(where + ": z_top must be above z_bottom");
      if (gauge.step < 0.0) throw std::invalid_argument(where + ": step must be positive");
      definitions.gauges.push_back(gauge);
    } else if (tokens[0] == "reference") {
      if (tokens.size() != 2) throw std::invalid_argument(where + ": expected 'reference PATH'");
      std::filesystem::path path(tokens[1]);
      if (path.is_relative()) path = std::filesystem::path(base_directory) / path;
      definitions.references.push_back(path.lexically_normal().string());
    } else {
      throw std::invalid_argument(where + ": unknown entry '" + tokens[0] +
                                  "' (use point, gauge or reference)");
    }
  }
  if (definitions.points.empty() && definitions.gauges.empty())
    throw std::invalid_argument(source + ": no point or gauge defined");
  return definitions;
}

ProbeDefinitions read_probe_definitions(const std::string& path) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return parse_probe_definitions(io::read_whole_file(path), path, base.empty() ? "." : base);
}

}  // namespace scree::postproc
