#include "gencase/xml_attributes.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace scree::gencase {

std::string to_lower(const std::string& text) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

namespace {

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

// Parses the whole of `text` as one finite number; false for anything else (including "nan",
// "inf", "1.0m" and the empty string).
bool parse_finite_number(const std::string& text, double& value) {
  const std::string trimmed = trim(text);
  if (trimmed.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double parsed = std::strtod(trimmed.c_str(), &end);
  if (end != trimmed.c_str() + trimmed.size() || errno == ERANGE || !std::isfinite(parsed))
    return false;
  value = parsed;
  return true;
}

}  // namespace

XmlAttributes::XmlAttributes(const tinyxml2::XMLElement& element, const std::string& file) {
  location_.file = file;
  location_.line = element.GetLineNum();
  location_.element = std::string("<") + element.Name() + ">";
  for (const tinyxml2::XMLAttribute* attribute = element.FirstAttribute(); attribute != nullptr;
       attribute = attribute->Next()) {
    const std::string name = attribute->Name();
    if (find(name) != nullptr) {
      fail("attribute '" + name + "' is given twice (names are case-insensitive); keep one");
    }
    attributes_.push_back({name, attribute->Value(), false});
  }
}

void XmlAttributes::fail(const std::string& message) const {
  throw GencaseError(location_, message);
}

XmlAttributes::Attribute* XmlAttributes::find(const std::string& name) {
  const std::string lower = to_lower(name);
  for (Attribute& attribute : attributes_)
    if (to_lower(attribute.name) == lower) return &attribute;
  return nullptr;
}

const XmlAttributes::Attribute* XmlAttributes::find(const std::string& name) const {
  return const_cast<XmlAttributes*>(this)->find(name);
}

bool XmlAttributes::has(const std::string& name) const {
  return find(name) != nullptr;
}

std::optional<std::string> XmlAttributes::take(const std::string& name) {
  if (std::find(known_names_.begin(), known_names_.end(), name) == known_names_.end())
    known_names_.push_back(name);
  Attribute* attribute = find(name);
  if (attribute == nullptr) return std::nullopt;
  attribute->used = true;
  return attribute->value;
}

std::string XmlAttributes::required_text(const std::string& name) {
  const auto value = take(name);
  if (!value) fail("required attribute '" + name + "' is missing; add " + name + "=\"...\"");
  return *value;
}

void XmlAttributes::fail_value(const std::string& name, const std::string& value,
                               const std::string& expected) const {
  fail("attribute " + name + "=\"" + value + "\" is not " + expected);
}

std::optional<double> XmlAttributes::number(const std::string& name) {
  const auto text = take(name);
  if (!text) return std::nullopt;
  double value = 0;
  if (!parse_finite_number(*text, value)) fail_value(name, *text, "a finite number");
  return value;
}

double XmlAttributes::number(const std::string& name, double fallback) {
  return number(name).value_or(fallback);
}

double XmlAttributes::required_number(const std::string& name) {
  if (!has(name)) {
    fail("required attribute '" + name + "' is missing; add " + name + "=\"...\"");
  }
  return *number(name);
}

std::optional<int> XmlAttributes::integer(const std::string& name) {
  const auto text = take(name);
  if (!text) return std::nullopt;
  const std::string trimmed = trim(*text);
  errno = 0;
  char* end = nullptr;
  const long parsed = std::strtol(trimmed.c_str(), &end, 10);
  if (trimmed.empty() || end != trimmed.c_str() + trimmed.size() || errno == ERANGE ||
      parsed < -1000000000L || parsed > 1000000000L)
    fail_value(name, *text, "an integer");
  return static_cast<int>(parsed);
}

std::optional<std::array<double, 3>> XmlAttributes::vector3(const std::string& name) {
  const auto text = take(name);
  if (!text) return std::nullopt;
  std::string spaced = *text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream in(spaced);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  std::array<double, 3> value{};
  if (words.size() != 3) fail_value(name, *text, "three numbers \"x y z\"");
  for (int axis = 0; axis < 3; ++axis)
    if (!parse_finite_number(words[axis], value[axis]))
      fail_value(name, *text, "three finite numbers \"x y z\"");
  return value;
}

std::array<double, 3> XmlAttributes::required_vector3(const std::string& name) {
  if (!has(name)) {
    fail("required attribute '" + name + "' is missing; add " + name + "=\"x y z\"");
  }
  return *vector3(name);
}

std::optional<bool> XmlAttributes::boolean(const std::string& name) {
  const auto text = take(name);
  if (!text) return std::nullopt;
  const std::string lower = to_lower(trim(*text));
  if (lower == "true" || lower == "1") return true;
  if (lower == "false" || lower == "0") return false;
  fail_value(name, *text, "true or false");
}

std::optional<std::string> XmlAttributes::choice(const std::string& name,
                                                 const std::vector<std::string>& allowed) {
  const auto text = take(name);
  if (!text) return std::nullopt;
  const std::string lower = to_lower(trim(*text));
  for (const std::string& option : allowed)
    if (lower == option) return lower;
  std::string list;
  for (const std::string& option : allowed) list += (list.empty() ? "" : ", ") + option;
  fail_value(name, *text, "one of: " + list);
}

void XmlAttributes::finish() const {
  for (const Attribute& attribute : attributes_) {
    if (attribute.used) continue;
    std::string list;
    for (const std::string& known : known_names_) list += (list.empty() ? "" : " ") + known;
    fail("unknown attribute '" + attribute.name + "'; " + location_.element + " takes: " + list);
  }
}

SourceLocation location_of(const tinyxml2::XMLElement& element, const std::string& file) {
  return {file, element.GetLineNum(), std::string("<") + element.Name() + ">"};
}

std::vector<const tinyxml2::XMLElement*> child_elements(const tinyxml2::XMLElement& parent,
                                                        const std::string& file,
                                                        const std::string& example) {
  std::vector<const tinyxml2::XMLElement*> children;
  for (const tinyxml2::XMLNode* node = parent.FirstChild(); node != nullptr;
       node = node->NextSibling()) {
    if (const tinyxml2::XMLElement* element = node->ToElement()) {
      children.push_back(element);
    } else if (const tinyxml2::XMLText* text = node->ToText()) {
      const std::string value = text->Value();
      if (value.find_first_not_of(" \t\r\n") != std::string::npos) {
        throw GencaseError(
            {file, text->GetLineNum(), location_of(parent, file).element},
            "unexpected text '" + value + "'; values go in attributes, e.g. " + example);
      }
    }
  }
  return children;
}

}  // namespace scree::gencase
