// The bodies' surfaces moved by the body poses of each frame: from <case>/body_surfaces.vtp
// (every body's surface at t = 0, cell array "body") and OUTPUT_DIR/body_poses.csv, one
// bodies_NNNNNN.vtp per frame and bodies.pvd, so that ParaView shows the rocks themselves.
//
// A vertex x0 of body b at frame time t goes to
//   x(t) = centre_b(t) + rotate(q_b(t), x0 - centre_b(0)),
// poses at t from body_poses.csv (interpolated between output times when t is not one of
// them, body_poses.hpp). Each moved file has the triangles, cell array "body", point arrays
// "body" (int32) and "velocity" (the rigid velocity V + omega x (x - centre), m/s) and field data
// TimeValue.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

#include "postproc/body_poses.hpp"
#include "postproc/vtk_particles.hpp"

namespace scree::postproc {

struct BodySurfaces {
  std::string source;
  vtkSmartPointer<vtkPolyData> mesh;     // as read, t = 0
  std::vector<std::int32_t> point_body;  // the body of each point (from its cells)
  std::int32_t largest_body = -1;
};

// "<case>/body_surfaces.vtp"
std::string case_body_surfaces_path(const std::string& case_directory);

// Reads and checks the file: polygons, a cell array "body" of non-negative indices, every point
// used by cells of one body only. Throws std::runtime_error naming the file and the fix.
BodySurfaces read_body_surfaces(const std::string& path);

// The surfaces at `time`. Throws std::runtime_error when a body of the surfaces is not in the
// table, or the table does not cover t = 0 or `time`.
vtkSmartPointer<vtkPolyData> move_body_surfaces(const BodySurfaces& surfaces,
                                                const BodyPoseTable& poses, double time);

struct BodyFrameTime {
  std::uint64_t frame_index = 0;
  double time = 0.0;
};

struct BodySurfaceSeriesOptions {
  std::string destination;  // folder of the .vtp files and the .pvd
  VtkCompression compression = VtkCompression::none;
  std::string base_name = "bodies";  // bodies_NNNNNN.vtp, bodies.pvd
  // A file is kept (not written again) when it is listed with the same time in the existing
  // .pvd and is newer than every input (body_poses.csv, body_surfaces.vtp), unless `force`.
  bool force = false;
  std::vector<std::string> input_paths;
};

struct BodySurfaceSeriesReport {
  std::uint64_t written = 0;
  std::uint64_t up_to_date = 0;      // kept as they were
  std::vector<std::string> skipped;  // "frame 12 (t = 0.12 s): <why>"
  std::string pvd_path;
};

// Writes base_name_NNNNNN.vtp for every frame (those up to date are kept) and base_name.pvd.
BodySurfaceSeriesReport write_body_surface_series(const BodySurfaces& surfaces,
                                                  const BodyPoseTable& poses,
                                                  const std::vector<BodyFrameTime>& frames,
                                                  const BodySurfaceSeriesOptions& options);

}  // namespace scree::postproc
