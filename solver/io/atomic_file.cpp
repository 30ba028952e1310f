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
std::string system_error_text() {
  return std::strerror(errno);
}
}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path)
    : path_(std::move(path)), temporary_path_(path_ + ".tmp") {
  descriptor_ = ::open(temporary_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (descriptor_ < 0) {
    throw std::runtime_error("cannot create '" + temporary_path_ + "': " + system_error_text() +
                             " (check that the output folder exists and is writable)");
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (descriptor_ >= 0) {
    ::close(descriptor_);
    ::unlink(temporary_path_.c_str());
  }
}

void AtomicFileWriter::write(const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  std::size_t written = 0;
  while (written < size) {
    const ssize_t result = ::write(descriptor_, bytes + written, size - written);
    if (result < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write '" + path_ + "': " + system_error_text() +
                               " (free disk space or choose another output folder)");
    }
    written += static_cast<std::size_t>(result);
  }
}

void AtomicFileWriter::commit() {
  const int descriptor = descriptor_;
  descriptor_ = -1;
  if (::fsync(descriptor) != 0 || ::close(descriptor) != 0) {
    const std::string reason = system_error_text();
    ::unlink(temporary_path_.c_str());
    throw std::runtime_error("cannot flush '" + path_ + "': " + reason);
  }
  if (std::rename(temporary_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = system_error_text();
    ::unlink(temporary_path_.c_str());
    throw std::runtime_error("cannot rename '" + temporary_path_ + "' to '" + path_ +
                             "': " + reason);
  }
}

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
  AtomicFileWriter writer(path);
  writer.write(data, size);
  writer.commit();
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
