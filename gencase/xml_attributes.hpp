// Strict access to the attributes of one XML element: each attribute is taken once by name
// (case-insensitive), parsed with a clear error, and finish() rejects any attribute nobody took.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "gencase/gencase_error.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace scree::gencase {

class XmlAttributes {
 public:
  XmlAttributes(const tinyxml2::XMLElement& element, const std::string& file);

  const SourceLocation& location() const { return location_; }
  [[noreturn]] void fail(const std::string& message) const;

  bool has(const std::string& name) const;
  // The raw text of an attribute, marking it as used; nullopt when absent.
  std::optional<std::string> take(const std::string& name);
  std::string required_text(const std::string& name);

  // Numbers must be finite; `fix` is appended to error messages ("use a value in metres").
  std::optional<double> number(const std::string& name);
  double number(const std::string& name, double fallback);
  double required_number(const std::string& name);
  std::optional<int> integer(const std::string& name);
  std::optional<std::array<double, 3>> vector3(const std::string& name);
  std::array<double, 3> required_vector3(const std::string& name);
  std::optional<bool> boolean(const std::string& name);
  // A keyword out of `allowed` (compared case-insensitively, returned lower-case).
  std::optional<std::string> choice(const std::string& name,
                                    const std::vector<std::string>& allowed);

  // Throws for any attribute that was not taken, listing the attributes this element knows.
  void finish() const;

 private:
  struct Attribute {
    std::string name;
    std::string value;
    bool used = false;
  };
  Attribute* find(const std::string& name);
  const Attribute* find(const std::string& name) const;
  [[noreturn]] void fail_value(const std::string& name, const std::string& value,
                               const std::string& expected) const;

  SourceLocation location_;
  std::vector<Attribute> attributes_;
  std::vector<std::string> known_names_;  // every name asked for, for the unknown-attribute error
};

std::string to_lower(const std::string& text);

// Where `element` is: the file, its line and "<name>".
SourceLocation location_of(const tinyxml2::XMLElement& element, const std::string& file);

// The child elements of `parent`, refusing stray text (comments are fine) with a message that
// ends with `example`, how a value is written instead (e.g. <box min="0 0 0" .../>).
std::vector<const tinyxml2::XMLElement*> child_elements(const tinyxml2::XMLElement& parent,
                                                        const std::string& file,
                                                        const std::string& example);

}  // namespace scree::gencase
