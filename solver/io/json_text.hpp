// JSON text pieces for the files Scree writes (run.json, measure results): a quoted, escaped
// string and a number (17 significant digits round-trip a double; non-finite values become null,
// as JSON has no NaN).
#pragma once

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace scree::io {

inline std::string json_string(const std::string& text) {
  std::ostringstream out;
  out << '"';
  for (const char c : text) {
    switch (c) {
      case '"':
        out << "\\\"";
        break;
      case '\\':
        out << "\\\\";
        break;
      case '\n':
        out << "\\n";
        break;
      case '\t':
        out << "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
              << std::dec;
        } else {
          out << c;
        }
    }
  }
  out << '"';
  return out.str();
}

inline std::string json_number(double value, int significant_digits = 10) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::setprecision(significant_digits) << value;
  return out.str();
}

}  // namespace scree::io
