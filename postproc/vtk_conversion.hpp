// `scree-postproc vtk`: every frame of a solver output folder to one .vtp, plus a .pvd
// collection with the physical times. Incremental: a .vtp newer than its frame (and written with
// the same settings) is kept; a missing or damaged frame is named and skipped, and whatever was
// converted from it before is kept in the collection. With body poses and surfaces, the bodies'
// surfaces are written per frame too (bodies_NNNNNN.vtp, bodies.pvd).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "postproc/particle_filter.hpp"
#include "postproc/vtk_particles.hpp"

namespace scree::postproc {

struct VtkConversionOptions {
  std::string output_directory;  // the solver output folder (frames/)
  std::string destination;       // where .vtp/.pvd go; default OUTPUT_DIR/vtk
  ParticleFilter filter;
  std::uint64_t every = 1;  // frames whose index is a multiple of this
  VtkCompression compression = VtkCompression::none;
  bool force = false;                   // convert even frames whose .vtp is up to date
  std::string base_name = "particles";  // particles_NNNNNN.vtp, particles.pvd
  // Body surfaces (body_surface_frames.hpp): written when the run has body_poses.csv and the
  // case (this folder, else found as find_case_directory does) has body_surfaces.vtp.
  std::string case_directory;
  bool body_surfaces = true;
};

struct VtkConversionReport {
  std::uint64_t converted = 0;
  std::uint64_t up_to_date = 0;            // kept, not converted again
  std::vector<std::string> damaged;        // "frame_000003.bin: <reason>"
  std::vector<std::string> missing_names;  // gaps in the frame numbering
  std::string pvd_path;
  std::uint64_t collection_size = 0;  // DataSet entries in the .pvd
  // Body surfaces: bodies_NNNNNN.vtp written, frames skipped (no pose at their time) and why
  // there are none when there are none.
  std::uint64_t body_frames = 0;      // bodies_NNNNNN.vtp written
  std::uint64_t body_up_to_date = 0;  // kept (newer than body_poses.csv and the surfaces)
  std::vector<std::string> body_skipped;
  std::string body_pvd_path;  // empty when none was written
  std::string body_note;
};

// "particles_000042.vtp"
std::string vtp_file_name(const std::string& base_name, std::uint64_t frame_index);

// Runs the conversion; `log` (may be null) gets one line per frame. Throws std::runtime_error
// for problems that stop everything (no frames folder, cannot write the destination).
VtkConversionReport convert_frames_to_vtk(const VtkConversionOptions& options, std::ostream* log);

}  // namespace scree::postproc
