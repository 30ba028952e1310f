// The bodies' surfaces for ParaView: <case>/body_surfaces.vtp, one vtkPolyData of triangles
// holding every body's placed surface mesh in world coordinates at t = 0 (metres), with the
// cell-data array "body" (int32, the body index of bodies.txt). `scree-postproc vtk` moves them
// with the poses of body_poses.csv, so a run shows rocks, not dots (docs/formats.md).
//
// Each body's vertices are its own points (no point is shared between bodies). Mesh bodies
// contribute the repaired, placed mesh that was voxelized (mesh_shapes.cpp); generated rocks
// add theirs to the same list. Built only with geometry (the mesh type) and postproc (VTK).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace scree::gencase {

struct BodySurface {
  std::uint32_t body = 0;  // index into bodies.txt
  geometry::Mesh mesh;     // world coordinates at t = 0, m
};

// "<case>/body_surfaces.vtp"
std::string body_surfaces_path(const std::string& case_directory);

// Writes the surfaces to `path` atomically (path.tmp, fsync, rename; appended raw binary).
// Throws std::invalid_argument for a triangle indexing past its mesh's vertices and
// std::runtime_error naming the file when it cannot be written.
void write_body_surfaces(const std::string& path, const std::vector<BodySurface>& surfaces);

}  // namespace scree::gencase
