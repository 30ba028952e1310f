#include "gencase/memory_guard.hpp"

#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace scree::gencase {

namespace {

constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > kSaturated / a) return kSaturated;
  return a * b;
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return b > kSaturated - a ? kSaturated : a + b;
}

}  // namespace

MemoryEstimate estimate_generation_memory(std::uint64_t boundary, std::uint64_t body,
                                          std::uint64_t fluid) {
  MemoryEstimate estimate;
  estimate.particles = saturating_add(saturating_add(boundary, body), fluid);
  estimate.bytes =
      saturating_add(saturating_add(saturating_multiply(estimate.particles, kFrameBytesPerParticle),
                                    saturating_multiply(boundary, kBoundaryKeyBytes)),
                     saturating_multiply(fluid, kFluidPointBytes));
  return estimate;
}

MemoryEstimate estimate_preview_memory(std::uint64_t particles) {
  return {particles, saturating_multiply(particles, kPreviewBytesPerParticle)};
}

std::optional<std::uint64_t> parse_mem_available(const std::string& meminfo_text) {
  std::istringstream lines(meminfo_text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    std::uint64_t value = 0;
    std::string unit;
    if (!(fields >> value)) return std::nullopt;
    fields >> unit;
    if (unit == "kB") return saturating_multiply(value, 1024);
    if (unit.empty()) return value;
    return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> read_available_memory(const std::string& meminfo_path) {
  std::ifstream in(meminfo_path);
  if (!in) return std::nullopt;
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_mem_available(text);
}

std::string format_bytes(std::uint64_t bytes) {
  static const char* const units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 6) {
    value /= 1024.0;
    ++unit;
  }
  std::ostringstream text;
  if (unit == 0) {
    text << bytes << " bytes";
  } else {
    text.setf(std::ios::fixed);
    text.precision(1);
    text << value << " " << units[unit];
  }
  return text.str();
}

void require_memory(const MemoryEstimate& estimate, std::optional<std::uint64_t> available,
                    const SourceLocation& location, const std::string& what,
                    const std::string& remedy) {
  if (!available || estimate.bytes <= *available) return;
  std::ostringstream message;
  message << what << " needs memory for up to " << estimate.particles << " particles: about "
          << format_bytes(estimate.bytes) << " (" << estimate.bytes << " bytes), but only "
          << format_bytes(*available) << " (" << *available
          << " bytes) is available (MemAvailable in /proc/meminfo); " << remedy;
  throw GencaseError(location, message.str());
}

std::string coarsen_remedy(double dp, int dimensions) {
  std::ostringstream text;
  text << "use a larger dp (now " << dp << " m; doubling it divides the count by "
       << (dimensions == 2 ? 4 : 8)
       << ") or a smaller domain and shapes, or run on a machine with more memory";
  return text.str();
}

}  // namespace scree::gencase
