#include "solver/io/case_directory.hpp"

#include <filesystem>
#include <stdexcept>

namespace scree::io {

std::string case_parameters_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "parameters.txt").string();
}

std::string case_particles_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "particles.bin").string();
}

void write_case_directory(const std::string& case_directory, const CaseData& data) {
  std::error_code error;
  std::filesystem::create_directories(case_directory, error);
  if (error) {
    throw std::runtime_error("cannot create case folder '" + case_directory +
                             "': " + error.message());
  }
  write_frame(case_particles_path(case_directory), data.particles);
  write_case_parameters(case_parameters_path(case_directory), data.parameters);
}

CaseData read_case_directory(const std::string& case_directory) {
  if (!std::filesystem::is_directory(case_directory)) {
    throw std::runtime_error("case folder '" + case_directory +
                             "' does not exist; create it with scree-gencase");
  }
  CaseData data;
  data.parameters = read_case_parameters(case_parameters_path(case_directory));
  data.particles = read_frame(case_particles_path(case_directory));
  for (const char* name : {"id", "kind", "position", "velocity", "density"}) {
    if (!data.particles.has_field(name)) {
      throw std::runtime_error(case_particles_path(case_directory) + ": missing field '" + name +
                               "'; regenerate the case with scree-gencase");
    }
  }
  if (data.particles.particle_count !=
      data.parameters.fluid_count + data.parameters.boundary_count) {
    throw std::runtime_error(case_directory + ": particles.bin holds " +
                             std::to_string(data.particles.particle_count) +
                             " particles but parameters.txt says " +
                             std::to_string(data.parameters.fluid_count) + " fluid + " +
                             std::to_string(data.parameters.boundary_count) +
                             " boundary; regenerate the case with scree-gencase");
  }
  return data;
}

}  // namespace scree::io
