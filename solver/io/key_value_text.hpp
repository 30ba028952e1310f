// The "key = value" text of the case files (parameters.txt, bodies.txt; docs/formats.md):
// formatting that round-trips exactly and strict parsing with errors naming file and line.
#pragma once

#include <array>
#include <cstdint>
#include <ostream>
#include <string>

namespace scree::io {

// A value as read, with its line for error messages.
struct KeyValueEntry {
  std::string value;
  int line = 0;
};

// Throws std::invalid_argument "<source>:<line>: <message>; regenerate the case with
// scree-gencase".
[[noreturn]] void fail_at(const std::string& source, int line, const std::string& message);

// Text without leading and trailing blanks (spaces, tabs, CR).
std::string trim(const std::string& text);

// Doubles with 17 significant digits (exact round trip), vectors space-separated, flags 0/1.
void format_value(std::ostream& out, const std::string& value);
void format_value(std::ostream& out, int value);
void format_value(std::ostream& out, std::uint64_t value);
void format_value(std::ostream& out, double value);
void format_value(std::ostream& out, const std::array<double, 3>& values);
void format_value(std::ostream& out, const std::array<double, 9>& values);
void format_value(std::ostream& out, const std::array<bool, 3>& values);

// Parse `entry` into `value`; `key` and `source` name it in errors. Strings must not be empty,
// counts not negative, numbers finite, vectors exactly as long as the array.
void parse_value(const KeyValueEntry& entry, std::string& value, const std::string& source,
                 const std::string& key);
void parse_value(const KeyValueEntry& entry, int& value, const std::string& source,
                 const std::string& key);
void parse_value(const KeyValueEntry& entry, std::uint64_t& value, const std::string& source,
                 const std::string& key);
void parse_value(const KeyValueEntry& entry, double& value, const std::string& source,
                 const std::string& key);
void parse_value(const KeyValueEntry& entry, std::array<double, 3>& values,
                 const std::string& source, const std::string& key);
void parse_value(const KeyValueEntry& entry, std::array<double, 9>& values,
                 const std::string& source, const std::string& key);
void parse_value(const KeyValueEntry& entry, std::array<bool, 3>& values, const std::string& source,
                 const std::string& key);

}  // namespace scree::io
