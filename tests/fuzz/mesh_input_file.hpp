// The mesh fuzz targets' input as a file: assimp reads files, and picks the reader by extension.
// The first input byte picks the format (STL, OBJ, PLY), the rest is written to a temporary file
// named after the process (libFuzzer runs one input at a time per process).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace scree::fuzz {

// Inputs above this are skipped: a run measures the parsers, not the time of large meshes.
inline constexpr std::size_t kMaximumMeshInputBytes = 64 * 1024;

class MeshInputFile {
 public:
  MeshInputFile(const std::uint8_t* data, std::size_t size) {
    static const char* const extensions[] = {".stl", ".obj", ".ply"};
    path_ = (std::filesystem::temp_directory_path() /
             ("scree_fuzz_mesh_" + std::to_string(getpid()) + extensions[data[0] % 3]))
                .string();
    std::ofstream file(path_, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  ~MeshInputFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  MeshInputFile(const MeshInputFile&) = delete;
  MeshInputFile& operator=(const MeshInputFile&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace scree::fuzz
