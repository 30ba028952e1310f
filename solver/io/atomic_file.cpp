#include "solver/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace scree::io {

namespace {
std::string system_error_text() { return std::strerror(errno); }
}  // namespace

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
  const std::string temporary_path = path + ".tmp";
  const int descriptor = ::open(temporary_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (descriptor < 0) {
    throw std::runtime_error("cannot create '" + temporary_path + "': " + system_error_text() +
                             " (check that the output folder exists and is writable)");
  }
  const char* bytes = static_cast<const char*>(data);
  std::size_t written = 0;
  while (written < size) {
    const ssize_t result = ::write(descriptor, bytes + written, size - written);
    if (result < 0) {
      if (errno == EINTR) continue;
      const std::string reason = system_error_text();
      ::close(descriptor);
      ::unlink(temporary_path.c_str());
      throw std::runtime_error("cannot write '" + path + "': " + reason +
                               " (free disk space or choose another output folder)");
    }
    written += static_cast<std::size_t>(result);
  }
  if (::fsync(descriptor) != 0 || ::close(descriptor) != 0) {
    const std::string reason = system_error_text();
    ::unlink(temporary_path.c_str());
    throw std::runtime_error("cannot flush '" + path + "': " + reason);
  }
  if (std::rename(temporary_path.c_str(), path.c_str()) != 0) {
    const std::string reason = system_error_text();
    ::unlink(temporary_path.c_str());
    throw std::runtime_error("cannot rename '" + temporary_path + "' to '" + path + "': " + reason);
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, content.data(), content.size());
}

std::string read_whole_file(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw std::runtime_error("cannot open '" + path + "': " + system_error_text());
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  if (stream.bad()) throw std::runtime_error("cannot read '" + path + "'");
  return buffer.str();
}

}  // namespace scree::io
