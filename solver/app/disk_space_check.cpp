#include "solver/app/disk_space_check.hpp"

#include <sys/statvfs.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace scree {

namespace {

constexpr std::uint64_t kOtherOutputBytes = std::uint64_t{16} << 20;

std::string describe_bytes(double bytes) {
  static const char* const units[] = {"B", "KB", "MB", "GB", "TB", "PB"};
  int unit = 0;
  while (bytes >= 1000.0 && unit < 5) {
    bytes /= 1000.0;
    ++unit;
  }
  std::ostringstream text;
  text << std::fixed << std::setprecision(unit == 0 ? 0 : 1) << bytes << " " << units[unit];
  return text.str();
}

}  // namespace

std::uint64_t encoded_frame_bytes(const io::Frame& frame) {
  // docs/formats.md: magic, version, dimensions, step, time, time step, frame index, particle
  // count, metadata count; per string a u32 length; per field name, type, components, element
  // count and byte count; field count; CRC and end marker.
  std::uint64_t bytes = 8 + 4 + 4 + 8 + 8 + 8 + 8 + 8 + 4 + 4 + 4 + 8;
  for (const auto& [key, value] : frame.metadata) bytes += 4 + key.size() + 4 + value.size();
  for (const io::FrameField& field : frame.fields)
    bytes += 4 + field.name.size() + 4 + 4 + 8 + 8 + field.bytes.size();
  return bytes;
}

std::uint64_t frames_to_write(double time, double time_max, double time_out, bool fresh) {
  if (!(time_out > 0) || !(time_max > time)) return fresh ? 2 : 1;
  const double intervals = std::ceil((time_max - time) / time_out);
  return static_cast<std::uint64_t>(intervals) + 1 + (fresh ? 1 : 0);
}

std::uint64_t available_disk_bytes(const std::string& folder) {
  struct statvfs file_system {};
  if (statvfs(folder.c_str(), &file_system) != 0) {
    throw std::runtime_error("cannot ask the free disk space of '" + folder +
                             "': " + std::strerror(errno));
  }
  return static_cast<std::uint64_t>(file_system.f_bavail) * file_system.f_frsize;
}

void require_disk_space(const std::string& folder, std::uint64_t frame_bytes, std::uint64_t frames,
                        std::uint64_t available_bytes) {
  // In double: a fuzzed or absurd case must not wrap the product around.
  const double needed = static_cast<double>(frame_bytes) * static_cast<double>(frames + 1) +
                        static_cast<double>(kOtherOutputBytes);
  if (needed <= static_cast<double>(available_bytes)) return;
  std::ostringstream message;
  message << "not enough disk space in '" << folder << "': " << frames << " frames of "
          << describe_bytes(static_cast<double>(frame_bytes)) << " need " << describe_bytes(needed)
          << " but " << describe_bytes(static_cast<double>(available_bytes))
          << " are available; free space, choose another output folder, or raise TimeOut "
             "(fewer frames) or dp (fewer particles) and regenerate the case";
  throw std::runtime_error(message.str());
}

}  // namespace scree
