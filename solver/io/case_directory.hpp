// A case directory, as written by scree-gencase and read by scree-solver (docs/formats.md):
//   <case>/parameters.txt   resolved parameters (CaseParameters)
//   <case>/particles.bin    the initial particles, a frame file (fields id, kind, position,
//                           velocity, density)
#pragma once

#include <string>

#include "solver/io/case_parameters.hpp"
#include "solver/io/frame.hpp"

namespace scree::io {

std::string case_parameters_path(const std::string& case_directory);
std::string case_particles_path(const std::string& case_directory);

struct CaseData {
  CaseParameters parameters;
  Frame particles;
};

// Creates the folder if needed and writes both files atomically.
void write_case_directory(const std::string& case_directory, const CaseData& data);
// Reads and checks both files (particle count and fields against the parameters).
CaseData read_case_directory(const std::string& case_directory);

}  // namespace scree::io
