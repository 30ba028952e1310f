// Atomic file output: write to "<path>.tmp", flush to disk, rename over <path>.
// A reader never sees a torn file: either the old content or the complete new one.
#pragma once

#include <cstddef>
#include <string>

namespace scree::io {

// Writes `size` bytes to `path` atomically. Throws std::runtime_error naming the file on failure
// (disk full, permission, missing folder) and leaves any previous file at `path` untouched.
void write_file_atomically(const std::string& path, const void* data, std::size_t size);
void write_file_atomically(const std::string& path, const std::string& content);

// Streams a file atomically: bytes go to "<path>.tmp"; commit() flushes and renames it over
// <path>. A writer destroyed without commit() removes the temporary file (nothing half-written
// is ever left under the final name).
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  void write(const void* data, std::size_t size);
  void commit();

 private:
  std::string path_;
  std::string temporary_path_;
  int descriptor_ = -1;
};

// Reads a whole file; throws std::runtime_error naming the file when it cannot be read.
std::string read_whole_file(const std::string& path);

}  // namespace scree::io
