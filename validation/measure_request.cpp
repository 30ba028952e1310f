#include <sstream>
#include <stdexcept>

#include "validation/measure.hpp"

namespace scree::validation {

namespace {

double parse_number(const std::string& key, const std::string& text) {
  std::istringstream in(text);
  double value = 0.0;
  in >> value;
  if (in.fail() || !in.eof())
    throw std::invalid_argument("option --" + key + " must be a number, got '" + text + "'");
  return value;
}

}  // namespace

double MeasureRequest::number(const std::string& key) const {
  return parse_number(key, text(key));
}

double MeasureRequest::number(const std::string& key, double fallback) const {
  const auto found = options.find(key);
  return found == options.end() ? fallback : parse_number(key, found->second);
}

std::string MeasureRequest::text(const std::string& key) const {
  const auto found = options.find(key);
  if (found == options.end())
    throw std::invalid_argument("this measure needs the option --" + key + " VALUE");
  return found->second;
}

std::string MeasureRequest::text(const std::string& key, const std::string& fallback) const {
  const auto found = options.find(key);
  return found == options.end() ? fallback : found->second;
}

}  // namespace scree::validation
