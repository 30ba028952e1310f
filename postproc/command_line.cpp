#include "postproc/command_line.hpp"

#include <stdexcept>

namespace scree::postproc {

double parse_number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::invalid_argument(what + ": '" + text + "' is not a number");
  }
  return value;
}

CommandLine::CommandLine(const std::vector<std::string>& arguments,
                         const std::map<std::string, int>& value_counts) {
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    const bool is_option = argument.size() > 2 && argument.compare(0, 2, "--") == 0;
    if (!is_option) {
      positional_.push_back(argument);
      continue;
    }
    const auto declared = value_counts.find(argument);
    if (declared == value_counts.end()) {
      std::string known;
      for (const auto& [name, count] : value_counts) known += " " + name;
      throw std::invalid_argument("unknown option '" + argument + "' (known:" + known + ")");
    }
    std::vector<std::string> option_values;
    for (int v = 0; v < declared->second; ++v) {
      if (i + 1 >= arguments.size()) {
        throw std::invalid_argument(argument + " needs " + std::to_string(declared->second) +
                                    " value(s)");
      }
      option_values.push_back(arguments[++i]);
    }
    values_[argument] = option_values;
    occurrences_.emplace(argument, option_values);
  }
}

const std::vector<std::string>& CommandLine::values(const std::string& option) const {
  const auto found = values_.find(option);
  if (found == values_.end()) throw std::invalid_argument(option + " is required");
  return found->second;
}

std::vector<std::string> CommandLine::all_values(const std::string& option) const {
  std::vector<std::string> collected;
  const auto range = occurrences_.equal_range(option);
  for (auto it = range.first; it != range.second; ++it)
    for (const std::string& value : it->second) collected.push_back(value);
  return collected;
}

std::string CommandLine::text(const std::string& option, const std::string& fallback) const {
  return has(option) ? values(option).front() : fallback;
}

double CommandLine::number(const std::string& option, double fallback) const {
  return has(option) ? parse_number(values(option).front(), option) : fallback;
}

std::vector<double> CommandLine::numbers(const std::string& option) const {
  std::vector<double> parsed;
  for (const std::string& value : values(option)) parsed.push_back(parse_number(value, option));
  return parsed;
}

}  // namespace scree::postproc
