#include "geometry/mesh_import.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace scree::geometry {
namespace {

std::runtime_error import_error(const std::string& path, const std::string& message) {
  return std::runtime_error("mesh file '" + path + "': " + message);
}

// A PLY header is checked before assimp sees it: assimp 5.2 crashes (SIGSEGV) or loops for
// minutes on some malformed PLY headers (found by tests/fuzz, fuzz_mesh and fuzz_mesh_import).
// Each header line must be one the PLY format defines (Turk 1994; paulbourke.net/dataformats/ply),
// the header must end with end_header, and no element may count more items than the file has
// bytes (a short file cannot ask for a huge allocation).
void check_ply_header(const std::string& path, std::ifstream& file, std::streamoff file_bytes) {
  constexpr std::streamoff kMaximumHeaderBytes = 64 * 1024;
  std::string header(static_cast<std::size_t>(std::min(file_bytes, kMaximumHeaderBytes)), '\0');
  file.seekg(0);
  file.read(header.data(), static_cast<std::streamsize>(header.size()));
  // assimp takes a file for PLY by its extension or by a "ply" (or "PLY") start, whatever follows.
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool ply_start = header.rfind("ply", 0) == 0 || header.rfind("PLY", 0) == 0;
  if (!ply_start && extension != ".ply") return;  // not a PLY file: assimp decides what it is
  const std::size_t first_end = header.find_first_of("\r\n");
  if (first_end == std::string::npos ||
      (header.substr(0, first_end) != "ply" && header.substr(0, first_end) != "PLY")) {
    throw import_error(path,
                       "a PLY file must start with a line 'ply'; export the mesh again (the "
                       "file is damaged or not a PLY file)");
  }
  static const std::set<std::string> types = {
      "char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
      "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  auto fail = [&](std::size_t line, const std::string& message) {
    throw import_error(path, "PLY header line " + std::to_string(line) + ": " + message +
                                 "; export the mesh again (the file is damaged)");
  };
  std::size_t line_number = 0;
  bool have_element = false;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = header.find_first_of("\r\n", begin);
    if (end == std::string::npos) fail(line_number + 1, "no end_header within the first 64 KiB");
    const std::string line = header.substr(begin, end - begin);
    begin = end + 1;
    if (header[end] == '\r' && begin < header.size() && header[begin] == '\n') ++begin;
    ++line_number;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    std::vector<std::string> rest;
    for (std::string word; words >> word;) rest.push_back(word);
    if (line_number == 1) continue;  // "ply"
    if (keyword == "end_header" && rest.empty()) return;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (rest.size() != 2 || (rest[0] != "ascii" && rest[0] != "binary_little_endian" &&
                               rest[0] != "binary_big_endian"))
        fail(line_number, "'" + line +
                              "' is not 'format ascii|binary_little_endian|"
                              "binary_big_endian 1.0'");
      continue;
    }
    if (keyword == "element") {
      std::size_t used = 0;
      unsigned long long count = 0;
      try {
        if (rest.size() == 2) count = std::stoull(rest[1], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (rest.size() != 2 || used != rest[1].size() || rest[1][0] == '-')
        fail(line_number, "'" + line + "' is not 'element NAME COUNT'");
      if (count > static_cast<unsigned long long>(file_bytes))
        fail(line_number, "element " + rest[0] + " counts " + rest[1] +
                              " items but the file has only " + std::to_string(file_bytes) +
                              " bytes");
      have_element = true;
      continue;
    }
    if (keyword == "property" && have_element) {
      const bool list = !rest.empty() && rest[0] == "list";
      if ((list && rest.size() == 4 && types.count(rest[1]) && types.count(rest[2])) ||
          (!list && rest.size() == 2 && types.count(rest[0])))
        continue;
    }
    std::string shown = line.substr(0, 60);
    for (char& c : shown)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    fail(line_number, "'" + shown + "' is not a PLY header line");
  }
}

}  // namespace

double metres_per_unit(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  throw std::invalid_argument("unknown length unit '" + unit + "': use m, cm or mm");
}

ImportedMesh import_mesh(const std::string& path, const ImportOptions& options) {
  const double scale_to_metres = metres_per_unit(options.unit);

  std::ifstream file(path, std::ios::binary);
  if (!file) throw import_error(path, "cannot be opened (does it exist? check the path)");
  file.seekg(0, std::ios::end);
  const std::streamoff file_bytes = file.tellg();
  if (file_bytes <= 0) {
    throw import_error(path, "the file is empty (0 bytes); export the mesh again");
  }
  check_ply_header(path, file, file_bytes);

  ImportedMesh result;

  Assimp::Importer importer;
  // Drop everything but positions so that aiProcess_JoinIdenticalVertices joins by position
  // (an STL repeats each corner with a different face normal).
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
          aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
          aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS | aiComponent_MATERIALS);
  const unsigned int flags = aiProcess_RemoveComponent | aiProcess_Triangulate |
                             aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                             aiProcess_ValidateDataStructure;
  // assimp 5.2 reads CR-only and CRLF line endings in STL, OBJ and PLY by itself (checked in
  // tests/geometry/test_mesh_import.cpp), so the file is handed over unchanged.
  // Read and validate first, then check the faces, then post-process: assimp 5.2's
  // triangulation aborts the process (ai_assert) on a face without indices or with an index
  // past the vertices, which some damaged files yield (found by tests/fuzz, fuzz_mesh_import).
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (scene != nullptr) {
    for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
      const aiMesh* mesh = scene->mMeshes[m];
      for (unsigned int f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        bool valid = face.mNumIndices > 0 && face.mIndices != nullptr;
        for (unsigned int i = 0; valid && i < face.mNumIndices; ++i)
          valid = face.mIndices[i] < mesh->mNumVertices;
        if (!valid) {
          throw import_error(path, "face " + std::to_string(f + 1) + " of mesh " +
                                       std::to_string(m + 1) +
                                       " has no corners or a corner past the vertices; the file "
                                       "is damaged: export the mesh again");
        }
      }
    }
    scene = importer.ApplyPostProcessing(flags);
  }
  const std::string point_cloud_advice =
      "Scree needs a closed triangle surface: reconstruct one (e.g. screened Poisson in MeshLab "
      "or CloudCompare) and export it as STL, PLY or OBJ";
  if (scene == nullptr &&
      std::string(importer.GetErrorString()).find("no faces") != std::string::npos) {
    // assimp's validation rejects meshes without faces: a point cloud.
    throw import_error(path, std::string("contains no triangles (assimp: ") +
                                 importer.GetErrorString() + "), a point cloud? " +
                                 point_cloud_advice);
  }
  if (scene == nullptr) {
    throw import_error(path, std::string("assimp cannot read it (") + importer.GetErrorString() +
                                 "); check that the file is a complete STL, OBJ or PLY");
  }

  // Merge all meshes, joining vertices at identical positions across meshes (assimp joins
  // within one mesh only).
  std::map<std::array<float, 3>, int> vertex_index;
  std::size_t point_count = 0;
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* source = scene->mMeshes[m];
    ++result.source_meshes;
    result.source_vertices += source->mNumVertices;
    point_count += source->mNumVertices;
    std::vector<int> local_to_global(source->mNumVertices, -1);
    auto global_index = [&](unsigned int local) {
      if (local_to_global[local] >= 0) return local_to_global[local];
      const aiVector3D& v = source->mVertices[local];
      // A NaN corner would reach CGAL as a silently "open" surface; name it instead.
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        throw import_error(path,
                           "a vertex has a coordinate that is not a finite number (NaN or "
                           "infinity); fix that vertex or export the mesh again");
      }
      const std::array<float, 3> key{v.x, v.y, v.z};
      auto [entry, inserted] =
          vertex_index.emplace(key, static_cast<int>(result.mesh.vertices.size()));
      if (inserted) {
        result.mesh.vertices.push_back(scale_to_metres *
                                       Eigen::Vector3d(double(v.x), double(v.y), double(v.z)));
      }
      local_to_global[local] = entry->second;
      return entry->second;
    };
    for (unsigned int f = 0; f < source->mNumFaces; ++f) {
      const aiFace& face = source->mFaces[f];
      if (face.mNumIndices != 3) {
        ++result.skipped_primitives;
        continue;
      }
      result.mesh.triangles.push_back({global_index(face.mIndices[0]),
                                       global_index(face.mIndices[1]),
                                       global_index(face.mIndices[2])});
    }
  }
  if (result.mesh.triangles.empty()) {
    throw import_error(path, "contains no triangles (" + std::to_string(point_count) +
                                 " vertices in " + std::to_string(result.source_meshes) +
                                 " meshes: a point cloud?); " + point_cloud_advice);
  }
  apply_placement(options.placement, result.mesh);
  return result;
}

}  // namespace scree::geometry
