#include "solver/io/key_value_text.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace scree::io {

namespace {

[[noreturn]] void fail_value(const KeyValueEntry& entry, const std::string& source,
                             const std::string& key, const std::string& expected) {
  fail_at(source, entry.line, "'" + key + " = " + entry.value + "' is not " + expected);
}

template <class T>
void parse_scalar(const KeyValueEntry& entry, T& value, const std::string& source,
                  const std::string& key, const char* expected) {
  std::istringstream in(entry.value);
  T parsed{};
  if (!(in >> parsed) || !(in >> std::ws).eof()) fail_value(entry, source, key, expected);
  value = parsed;
}

template <std::size_t N>
void format_numbers(std::ostream& out, const std::array<double, N>& values) {
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out << ' ';
    format_value(out, values[i]);
  }
}

template <std::size_t N>
void parse_numbers(const KeyValueEntry& entry, std::array<double, N>& values,
                   const std::string& source, const std::string& key) {
  std::istringstream in(entry.value);
  const std::string expected = std::to_string(N) + " numbers";
  for (double& component : values) {
    if (!(in >> component) || !std::isfinite(component)) fail_value(entry, source, key, expected);
  }
  if (!(in >> std::ws).eof()) fail_value(entry, source, key, expected);
}

}  // namespace

void fail_at(const std::string& source, int line, const std::string& message) {
  // A binary file's bytes are shown as '?': a NUL would cut the message short when printed.
  std::string printable = message;
  for (char& c : printable)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  throw std::invalid_argument(source + ":" + std::to_string(line) + ": " + printable +
                              "; regenerate the case with scree-gencase");
}

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

void format_value(std::ostream& out, const std::string& value) {
  out << value;
}
void format_value(std::ostream& out, int value) {
  out << value;
}
void format_value(std::ostream& out, std::uint64_t value) {
  out << value;
}
void format_value(std::ostream& out, double value) {
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
}
void format_value(std::ostream& out, const std::array<double, 3>& values) {
  format_numbers(out, values);
}
void format_value(std::ostream& out, const std::array<double, 9>& values) {
  format_numbers(out, values);
}
void format_value(std::ostream& out, const std::array<bool, 3>& values) {
  out << (values[0] ? 1 : 0) << ' ' << (values[1] ? 1 : 0) << ' ' << (values[2] ? 1 : 0);
}

void parse_value(const KeyValueEntry& entry, std::string& value, const std::string& source,
                 const std::string& key) {
  if (entry.value.empty()) fail_at(source, entry.line, "'" + key + "' is empty");
  value = entry.value;
}
void parse_value(const KeyValueEntry& entry, int& value, const std::string& source,
                 const std::string& key) {
  parse_scalar(entry, value, source, key, "an integer");
}
void parse_value(const KeyValueEntry& entry, std::uint64_t& value, const std::string& source,
                 const std::string& key) {
  // istream would wrap "-1" into a huge count.
  if (entry.value.find('-') != std::string::npos) fail_value(entry, source, key, "a count");
  parse_scalar(entry, value, source, key, "a count");
}
void parse_value(const KeyValueEntry& entry, double& value, const std::string& source,
                 const std::string& key) {
  parse_scalar(entry, value, source, key, "a number");
  if (!std::isfinite(value)) fail_value(entry, source, key, "a finite number");
}
void parse_value(const KeyValueEntry& entry, std::array<double, 3>& values,
                 const std::string& source, const std::string& key) {
  parse_numbers(entry, values, source, key);
}
void parse_value(const KeyValueEntry& entry, std::array<double, 9>& values,
                 const std::string& source, const std::string& key) {
  parse_numbers(entry, values, source, key);
}
void parse_value(const KeyValueEntry& entry, std::array<bool, 3>& values, const std::string& source,
                 const std::string& key) {
  std::istringstream in(entry.value);
  for (bool& component : values) {
    int flag = 0;
    if (!(in >> flag) || (flag != 0 && flag != 1)) fail_value(entry, source, key, "three 0/1");
    component = flag == 1;
  }
  if (!(in >> std::ws).eof()) fail_value(entry, source, key, "three 0/1");
}

}  // namespace scree::io
