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

// Reads a whole file; throws std::runtime_error naming the file when it cannot be read.
std::string read_whole_file(const std::string& path);

}  // namespace scree::io
