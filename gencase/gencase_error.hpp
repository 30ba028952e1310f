// The one error type of gencase: a message that names the file, the line and the element of the
// case XML that is wrong, and says what to change. main() prints what() and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace scree::gencase {

// Where something was written in a case file. line 0 means "the file as a whole".
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string element;  // e.g. "<box>"; empty for the file as a whole
};

// "file:line: <element>: message"
std::string describe_location(const SourceLocation& location);

class GencaseError : public std::runtime_error {
 public:
  GencaseError(const SourceLocation& location, const std::string& message)
      : std::runtime_error(describe_location(location) + message), location_(location) {}

  const SourceLocation& location() const { return location_; }

 private:
  SourceLocation location_;
};

inline std::string describe_location(const SourceLocation& location) {
  std::string text = location.file;
  if (location.line > 0) text += ":" + std::to_string(location.line);
  text += ": ";
  if (!location.element.empty()) text += location.element + ": ";
  return text;
}

}  // namespace scree::gencase
