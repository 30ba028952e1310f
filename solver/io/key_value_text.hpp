// The "key = value" text of the case files (parameters.txt, bodies.txt; docs/formats.md):
// formatting that round-trips exactly and strict parsing with errors naming file and line.
#pragma once

#include <array>
#include <cstdint>
#include <map>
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

// Fills a record from the entries of one "[title]" section (starting at `section_line`):
// `visit_all(record, visit)` names every key of the record with its member; each is required
// and parsed with parse_value, and a key it does not name is refused. Used by the sections of
// bodies.txt and materials.txt.
template <class Record, class VisitAll>
void parse_section_record(const std::map<std::string, KeyValueEntry>& entries, int section_line,
                          const std::string& title, const std::string& source, Record& record,
                          VisitAll&& visit_all) {
  std::size_t known = 0;
  visit_all(record, [&](const std::string& key, auto& value) {
    const auto found = entries.find(key);
    if (found == entries.end())
      fail_at(source, section_line, "[" + title + "] has no '" + key + "'");
    parse_value(found->second, value, source, key);
    ++known;
  });
  if (known == entries.size()) return;
  for (const auto& entry : entries) {
    bool is_known = false;
    visit_all(record, [&](const std::string& name, auto&) { is_known |= name == entry.first; });
    if (!is_known)
      fail_at(source, entry.second.line, "unknown key '" + entry.first + "' in [" + title + "]");
  }
}

}  // namespace scree::io
