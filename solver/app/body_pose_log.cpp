#include "solver/app/body_pose_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "solver/io/atomic_file.hpp"

namespace scree {

namespace {

constexpr const char* kHeader = "time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n";

}  // namespace

void BodyPoseLog::truncate_after(double time) const {
  std::ifstream in(path_);
  if (!in) return;
  std::string kept, line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == 't') {
      kept += line + "\n";
      continue;
    }
    const auto comma = line.find(',');
    if (comma == std::string::npos) continue;  // a torn last row
    // Rows of one output carry the same text for its time; keep those not after the restart.
    try {
      if (std::stod(line.substr(0, comma)) <= time * (1.0 + 1e-12)) kept += line + "\n";
    } catch (const std::exception&) {
    }
  }
  io::write_file_atomically(path_.string(), kept);
}

void BodyPoseLog::append(double time, const bodies::BodySystem& bodies) const {
  std::ostringstream rows;
  const bool fresh = !std::filesystem::exists(path_);
  if (fresh) rows << kHeader;
  char buffer[512];
  for (std::size_t b = 0; b < bodies.body_count(); ++b) {
    const RigidBodyState& s = bodies.states[b];
    std::snprintf(buffer, sizeof(buffer),
                  "%.17g,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                  "%.9g\n",
                  time, b, s.centre.x, s.centre.y, s.centre.z, s.orientation.w, s.orientation.x,
                  s.orientation.y, s.orientation.z, s.velocity.x, s.velocity.y, s.velocity.z,
                  s.angular_velocity.x, s.angular_velocity.y, s.angular_velocity.z);
    rows << buffer;
  }
  const std::string text = rows.str();
  const int descriptor = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (descriptor < 0)
    throw std::runtime_error("cannot open '" + path_.string() + "': " + std::strerror(errno));
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t result = ::write(descriptor, text.data() + written, text.size() - written);
    if (result < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(descriptor);
      throw std::runtime_error("cannot write '" + path_.string() + "': " + reason +
                               " (is the disk full?)");
    }
    written += static_cast<std::size_t>(result);
  }
  ::fsync(descriptor);
  ::close(descriptor);
}

}  // namespace scree
