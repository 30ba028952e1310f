// Result records and the stability map as JSON (validation/README.md), and the printed tables.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "dem_validation.hpp"

namespace scree::dem_validation {

namespace {

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// Shortest round-trip form; NaN and infinities (a failed scene) as null.
std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::string json_bool(bool value) {
  return value ? "true" : "false";
}

// File names keep letters, digits, '.', '-' and '_'; anything else becomes '_'.
std::string file_safe(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '-' || c == '_';
    out += keep ? c : '_';
  }
  return out;
}

}  // namespace

std::string device_description() {
  std::string model = "CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

std::string today() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[16];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d", &utc);
  return buffer;
}

Metric& ResultRecord::add(const std::string& name, double value, double tolerance,
                          const std::string& unit, const std::string& description) {
  Metric metric;
  metric.name = name;
  metric.value = value;
  metric.tolerance = tolerance;
  metric.comparison = "<=";
  metric.pass = std::isfinite(value) && value <= tolerance;
  metric.unit = unit;
  metric.description = description;
  metrics.push_back(metric);
  return metrics.back();
}

const Metric& ResultRecord::headline_metric() const {
  for (const Metric& metric : metrics)
    if (metric.name == headline) return metric;
  throw std::logic_error("record " + case_name + " has no headline metric " + headline);
}

const Metric& ResultRecord::gate_metric() const {
  const std::string& name = gate.empty() ? headline : gate;
  for (const Metric& metric : metrics)
    if (metric.name == name) return metric;
  throw std::logic_error("record " + case_name + " has no gate metric " + name);
}

void ResultRecord::finish() {
  pass = !metrics.empty();
  for (const Metric& metric : metrics) pass = pass && metric.pass;
}

std::string record_json(const ResultRecord& r) {
  std::ostringstream out;
  out << "{\"case\": " << json_string(r.case_name) << ", \"title\": " << json_string(r.title)
      << ", \"backend\": " << json_string(r.backend)
      << ", \"device\": " << json_string(r.device.empty() ? device_description() : r.device)
      << ", \"date\": " << json_string(today()) << ",\n \"reference\": " << json_string(r.reference)
      << ",\n \"resolution\": " << json_string(r.resolution)
      << ", \"resolution_index\": " << r.resolution_index << ", \"dp\": " << json_number(r.dp)
      << ", \"particles\": " << r.particles << ",\n \"steps\": " << r.steps
      << ", \"wall_seconds\": " << json_number(r.wall_seconds)
      << ", \"status\": " << json_string(r.status) << ",\n \"metrics\": [";
  for (std::size_t i = 0; i < r.metrics.size(); ++i) {
    const Metric& m = r.metrics[i];
    out << (i ? ",\n  " : "\n  ") << "{\"name\": " << json_string(m.name)
        << ", \"value\": " << json_number(m.value)
        << ", \"tolerance\": " << json_number(m.tolerance)
        << ", \"comparison\": " << json_string(m.comparison) << ", \"pass\": " << json_bool(m.pass)
        << ", \"unit\": " << json_string(m.unit)
        << ", \"description\": " << json_string(m.description) << "}";
  }
  const Metric& headline = r.headline_metric();
  out << "],\n \"error\": {\"name\": " << json_string(headline.name)
      << ", \"value\": " << json_number(headline.value) << "},\n \"pass\": " << json_bool(r.pass)
      << "}\n";
  return out.str();
}

std::string record_file_name(const ResultRecord& r) {
  return file_safe(r.case_name) + "__" + file_safe(r.resolution) + "__" + file_safe(r.backend) +
         ".json";
}

std::string stability_json(const std::vector<StabilityRun>& runs) {
  std::ostringstream out;
  out << "{\"map\": \"dem\", \"title\": "
      << json_string(
             "DEM impact stability: material stiffness x time step (multiple of the contact "
             "time-step bound) x DEM sub-stepping")
      << ", \"backend\": \"cpu\", \"device\": " << json_string(device_description())
      << ", \"date\": " << json_string(today())
      << ",\n \"axes\": [\"material\", \"step_multiplier\", \"substeps\"],\n \"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const StabilityRun& s = runs[i];
    out << (i ? ",\n  " : "\n  ") << "{\"material\": " << json_string(s.material)
        << ", \"young_modulus\": " << json_number(s.young_modulus)
        << ", \"step_multiplier\": " << json_number(s.step_multiplier)
        << ", \"substeps\": " << json_bool(s.substeps) << ", \"bound\": " << json_number(s.bound)
        << ", \"time_step\": " << json_number(s.time_step)
        << ", \"substep\": " << json_number(s.substep)
        << ", \"substeps_taken\": " << s.substeps_taken
        << ", \"restitution\": " << json_number(s.restitution)
        << ", \"restitution_requested\": " << json_number(s.restitution_requested)
        << ", \"penetration_dp\": " << json_number(s.penetration_dp)
        << ", \"stable\": " << json_bool(s.stable) << ", \"reason\": " << json_string(s.reason)
        << ", \"simulated_time\": " << json_number(s.simulated_time)
        << ", \"wall_seconds\": " << json_number(s.wall_seconds) << "}";
  }
  out << "]}\n";
  return out.str();
}

std::string record_table(const std::vector<ResultRecord>& records) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-18s %-10s %9s  %-42s %10s %9s  %-4s %8s\n", "case",
                "resolution", "particles", "headline", "error", "tolerance", "pass", "seconds");
  out << line;
  for (const ResultRecord& r : records) {
    const Metric& h = r.headline_metric();
    std::snprintf(line, sizeof line, "%-18s %-10s %9zu  %-42s %10.4g %9.4g  %-4s %8.1f\n",
                  r.case_name.c_str(), r.resolution.c_str(), r.particles, h.name.c_str(), h.value,
                  h.tolerance, h.pass ? "yes" : "NO", r.wall_seconds);
    out << line;
    for (const Metric& m : r.metrics) {
      if (m.name == h.name) continue;
      std::snprintf(line, sizeof line, "%-18s %-10s %9s    %-40s %10.4g %9.4g  %-4s\n", "", "", "",
                    m.name.c_str(), m.value, m.tolerance, m.pass ? "yes" : "NO");
      out << line;
    }
  }
  return out.str();
}

std::string stability_table(const std::vector<StabilityRun>& runs) {
  std::ostringstream out;
  char line[320];
  std::snprintf(line, sizeof line, "%-10s %9s %5s %-8s %10s %4s %7s %7s %7s %8s  %-6s %s\n",
                "material", "E (Pa)", "dt/b", "substeps", "dt (s)", "n", "sub/b", "e", "e_asked",
                "pen (dp)", "stable", "reason");
  out << line;
  for (const StabilityRun& s : runs) {
    std::snprintf(
        line, sizeof line, "%-10s %9.2e %5.1f %-8s %10.3e %4d %7.3f %7.4f %7.3f %8.4f  %-6s %s\n",
        s.material.c_str(), s.young_modulus, s.step_multiplier, s.substeps ? "on" : "off",
        s.time_step, s.substeps_taken, s.substep / s.bound, s.restitution, s.restitution_requested,
        s.penetration_dp, s.stable ? "yes" : "NO", s.reason.c_str());
    out << line;
  }
  return out.str();
}

double wall_clock() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

}  // namespace scree::dem_validation
