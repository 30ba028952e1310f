// Mesh writers (STL ASCII/binary, OBJ, PLY ASCII/binary) for repaired meshes, procedural
// shapes and test fixtures. Coordinates are written as stored (metres unless scaled).
#pragma once

#include <string>

#include "geometry/mesh.hpp"

namespace scree::geometry {

/// All writers throw std::runtime_error naming the file when it cannot be written.
/// `line_ending` lets tests reproduce files from the wild ("\r" for CR-only, "\r\n").
void write_stl_ascii(const std::string& path, const Mesh& mesh,
                     const std::string& line_ending = "\n");
void write_stl_binary(const std::string& path, const Mesh& mesh);
void write_obj(const std::string& path, const Mesh& mesh, const std::string& line_ending = "\n");
void write_ply_ascii(const std::string& path, const Mesh& mesh,
                     const std::string& line_ending = "\n");
/// Little-endian binary PLY (float32 vertices, uint8 count + int32 indices per face).
void write_ply_binary(const std::string& path, const Mesh& mesh,
                      const std::string& header_line_ending = "\n");

}  // namespace scree::geometry
