#include "solver/io/case_parameters.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "solver/io/atomic_file.hpp"
#include "solver/io/key_value_text.hpp"

namespace scree::io {

namespace {

// The one list of keys: format and parse both walk it, so they cannot drift apart.
template <class Parameters, class Visitor>
void visit_parameters(Parameters& p, Visitor&& visit) {
  visit("name", p.name);
  visit("dimensions", p.dimensions);
  visit("gravity", p.gravity);
  visit("rhop0", p.reference_density);
  visit("gamma", p.gamma);
  visit("coefsound", p.coefsound);
  visit("speed_of_sound", p.speed_of_sound);
  visit("hdp", p.hdp);
  visit("smoothing_length", p.smoothing_length);
  visit("CFLnumber", p.cfl_number);
  visit("eos_b", p.eos_b);
  visit("fluid_height", p.fluid_height);
  visit("dp", p.dp);
  visit("fluid_particle_mass", p.fluid_particle_mass);
  visit("boundary_particle_mass", p.boundary_particle_mass);
  visit("domain_min", p.domain_min);
  visit("domain_max", p.domain_max);
  visit("periodic", p.periodic);
  visit("StepAlgorithm", p.step_algorithm);
  visit("VerletSteps", p.verlet_steps);
  visit("Kernel", p.kernel);
  visit("ViscoTreatment", p.viscosity_treatment);
  visit("Visco", p.viscosity);
  visit("ViscoBoundFactor", p.viscosity_boundary_factor);
  visit("DensityDT", p.density_diffusion);
  visit("DensityDTvalue", p.density_diffusion_value);
  visit("TimeMax", p.time_max);
  visit("TimeOut", p.time_out);
  visit("DtIni", p.dt_initial);
  visit("DtMin", p.dt_min);
  visit("RhopOutMin", p.rhop_out_min);
  visit("RhopOutMax", p.rhop_out_max);
  visit("GravityRampTime", p.gravity_ramp_time);
  visit("MaxLostFraction", p.max_lost_fraction);
  visit("DtMinMaxSteps", p.dt_min_max_steps);
  visit("CellDivisions", p.cell_divisions);
  visit("RigidAlgorithm", p.rigid_algorithm);
  visit("RigidSubstepsMax", p.rigid_substeps_max);
  visit("Shifting", p.shifting);
  visit("ShiftCoef", p.shift_coefficient);
  visit("ShiftTFS", p.shift_free_surface_threshold);
  visit("TensileCorrection", p.tensile_correction);
  visit("fluid_count", p.fluid_count);
  visit("boundary_count", p.boundary_count);
}

}  // namespace

std::string format_case_parameters(const CaseParameters& parameters) {
  std::ostringstream out;
  out << "# scree case parameters, format 1 (docs/formats.md)\n";
  visit_parameters(parameters, [&](const char* key, const auto& value) {
    out << key << " = ";
    format_value(out, value);
    out << '\n';
  });
  return out.str();
}

CaseParameters parse_case_parameters(const std::string& text, const std::string& source) {
  std::map<std::string, KeyValueEntry> entries;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line.substr(0, line.find('#')));
    if (content.empty()) continue;
    const auto equals = content.find('=');
    if (equals == std::string::npos)
      fail_at(source, line_number, "'" + content + "' is not 'key = value'");
    const std::string key = trim(content.substr(0, equals));
    if (entries.count(key)) fail_at(source, line_number, "key '" + key + "' given twice");
    entries[key] = {trim(content.substr(equals + 1)), line_number};
  }
  CaseParameters parameters;
  std::set<std::string> known;
  visit_parameters(parameters, [&](const char* key, auto& value) {
    known.insert(key);
    const auto found = entries.find(key);
    if (found != entries.end()) parse_value(found->second, value, source, key);
  });
  for (const auto& [key, entry] : entries) {
    if (!known.count(key))
      fail_at(source, entry.line, "unknown key '" + key + "' (this build does not know it)");
  }
  for (const char* required : {"dp", "speed_of_sound", "smoothing_length", "eos_b",
                               "fluid_particle_mass", "domain_min", "domain_max"}) {
    if (!entries.count(required)) {
      throw std::invalid_argument(source + ": required key '" + std::string(required) +
                                  "' is missing; regenerate the case with scree-gencase");
    }
  }
  validate_case_parameters(parameters, source);
  return parameters;
}

void validate_case_parameters(const CaseParameters& p, const std::string& source) {
  auto fail = [&](const std::string& message) {
    throw std::invalid_argument(source + ": " + message);
  };
  if (p.dimensions != 2 && p.dimensions != 3) fail("dimensions must be 2 or 3");
  if (!(p.dp > 0)) fail("dp must be positive (the particle spacing in metres)");
  for (int axis = 0; axis < 3; ++axis) {
    if (p.dimensions == 2 && axis == 1) continue;
    if (!(p.domain_max[axis] > p.domain_min[axis]))
      fail("domain_max must exceed domain_min on every axis");
    if (p.domain_max[axis] - p.domain_min[axis] < p.dp)
      fail("the domain is smaller than dp on axis " + std::string(1, "xyz"[axis]) +
           "; reduce dp or enlarge the domain");
  }
  if (p.dimensions == 2 && p.periodic[1]) fail("a 2D case (x-z plane) cannot be periodic in y");
  if (!(p.reference_density > 0)) fail("rhop0 must be positive");
  if (!(p.gamma >= 1)) fail("gamma must be at least 1 (7 for water)");
  if (!(p.speed_of_sound > 0)) fail("speed_of_sound must be positive");
  if (!(p.smoothing_length > 0)) fail("smoothing_length must be positive");
  if (!(p.hdp >= 1.0 && p.hdp <= 4.0)) fail("hdp (h/dp) must be in [1, 4]; 2 is usual");
  if (!(p.cfl_number > 0 && p.cfl_number <= 1.0)) fail("CFLnumber must be in (0, 1]; 0.2 is usual");
  if (!(p.fluid_particle_mass > 0)) fail("fluid_particle_mass must be positive");
  if (p.step_algorithm != "symplectic" && p.step_algorithm != "verlet")
    fail("StepAlgorithm '" + p.step_algorithm + "' is not symplectic or verlet");
  if (p.kernel != "wendland" && p.kernel != "cubic")
    fail("Kernel '" + p.kernel + "' is not wendland or cubic");
  if (p.viscosity_treatment != "artificial" && p.viscosity_treatment != "laminar")
    fail("ViscoTreatment '" + p.viscosity_treatment + "' is not artificial or laminar");
  if (!(p.viscosity >= 0)) fail("Visco must not be negative");
  if (p.density_diffusion != "none" && p.density_diffusion != "molteni" &&
      p.density_diffusion != "fourtakas")
    fail("DensityDT '" + p.density_diffusion + "' is not none, molteni or fourtakas");
  if (!(p.density_diffusion_value >= 0 && p.density_diffusion_value <= 1))
    fail("DensityDTvalue must be in [0, 1]; 0.1 is usual");
  if (!(p.time_max > 0)) fail("TimeMax must be positive");
  if (!(p.time_out > 0)) fail("TimeOut must be positive");
  if (p.time_max / p.time_out > 1e7) fail("TimeMax / TimeOut asks for more than 1e7 frames");
  if (!(p.rhop_out_min < p.reference_density && p.rhop_out_max > p.reference_density))
    fail("RhopOutMin < rhop0 < RhopOutMax must hold");
  if (!(p.max_lost_fraction > 0 && p.max_lost_fraction <= 1)) fail("MaxLostFraction in (0, 1]");
  if (p.verlet_steps < 1) fail("VerletSteps must be at least 1");
  if (p.cell_divisions != 1 && p.cell_divisions != 2) fail("CellDivisions must be 1 or 2");
  if (p.dt_min_max_steps < 1) fail("DtMinMaxSteps must be at least 1");
  if (p.rigid_algorithm != "fixed" && p.rigid_algorithm != "sph" && p.rigid_algorithm != "dem")
    fail("RigidAlgorithm '" + p.rigid_algorithm + "' is not fixed, sph or dem");
  if (p.rigid_substeps_max < 1) fail("RigidSubstepsMax must be at least 1 (1: no sub-steps)");
  if (p.shifting != "none" && p.shifting != "nobound" && p.shifting != "full")
    fail("Shifting '" + p.shifting + "' is not none, nobound or full");
  if (!(p.shift_coefficient <= 0))
    fail(
        "ShiftCoef must not be positive (-2 is usual: the particles move down the "
        "concentration gradient)");
  if (!(p.shift_free_surface_threshold < p.dimensions))
    fail(
        "ShiftTFS must be below the number of dimensions (1.5 in 2D and 2.75 in 3D are usual; 0: "
        "no "
        "free-surface detection; negative: those defaults)");
  if (!(p.tensile_correction >= 0 && std::isfinite(p.tensile_correction)))
    fail("TensileCorrection must be a finite number >= 0 (0: off; 0.2 is usual)");
}

void write_case_parameters(const std::string& path, const CaseParameters& parameters) {
  write_file_atomically(path, format_case_parameters(parameters));
}

CaseParameters read_case_parameters(const std::string& path) {
  return parse_case_parameters(read_whole_file(path), path);
}

}  // namespace scree::io
