// A small command-line parser for the subcommands: positional arguments and --options, each
// option declared with the number of values it takes (0 for a flag). Unknown options, missing
// values and malformed numbers are errors that name the option.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace scree::postproc {

class CommandLine {
 public:
  // `value_counts`: option name (with "--") -> number of values. Throws std::invalid_argument.
  CommandLine(const std::vector<std::string>& arguments,
              const std::map<std::string, int>& value_counts);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& option) const { return values_.count(option) != 0; }
  // The values of the option's last occurrence.
  const std::vector<std::string>& values(const std::string& option) const;
  // Every occurrence of a repeatable option, one value each.
  std::vector<std::string> all_values(const std::string& option) const;
  std::string text(const std::string& option, const std::string& fallback) const;
  double number(const std::string& option, double fallback) const;
  std::vector<double> numbers(const std::string& option) const;  // requires the option

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> values_;
  std::multimap<std::string, std::vector<std::string>> occurrences_;
};

// Parses a whole string as a double; throws std::invalid_argument naming `what`.
double parse_number(const std::string& text, const std::string& what);

}  // namespace scree::postproc
