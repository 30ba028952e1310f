// The case preview: <case>/preview.vtp, the initial particles as VTK poly data for a look in
// ParaView before running, written with postproc's particle writer (built only with postproc).
//
// Point arrays: type (0 fluid, 1 boundary, 2 body), body_id (-1 for non-body particles), id,
// velocity, density (as postproc writes a frame), and material (int32: an index into the
// field-data string array material_names, the bodies' materials in order of first appearance
// in bodies.txt; -1 for fluid and boundary particles).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solver/io/case_directory.hpp"

namespace scree::gencase {

std::string preview_path(const std::string& case_directory);

/// The distinct body materials in order of first appearance, and each body's index into them.
struct MaterialTable {
  std::vector<std::string> names;
  std::vector<std::int32_t> body_material;  ///< per body index
};
MaterialTable make_material_table(const io::CaseData& data);

/// Writes preview_path(case_directory) atomically. Throws std::runtime_error naming the file.
void write_case_preview(const std::string& case_directory, const io::CaseData& data);

}  // namespace scree::gencase
