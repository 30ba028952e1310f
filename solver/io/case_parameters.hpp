// The resolved parameters of a case: what gencase decided and the solver runs with.
// Stored as "<case dir>/parameters.txt" (docs/formats.md, "Case parameters"): one "key = value"
// per line, '#' comments, every key required unless it has a default below.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace scree::io {

struct CaseParameters {
  std::string name = "case";
  int dimensions = 3;  // 2: the x-z plane (y = 0), real 2D kernels; 3: full 3D

  // Constants (DualSPHysics names in comments).
  std::array<double, 3> gravity = {0.0, 0.0, -9.81};
  double reference_density = 1000.0;  // rhop0
  double gamma = 7.0;                 // gamma
  double coefsound = 20.0;            // coefsound: c0 = coefsound sqrt(g fluid_height)
  double speed_of_sound = 0.0;        // c0 (resolved)
  double hdp = 2.0;                   // h / dp
  double smoothing_length = 0.0;      // h (resolved)
  double cfl_number = 0.2;            // CFLnumber
  double eos_b = 0.0;                 // B = c0^2 rhop0 / gamma (resolved)
  double fluid_height = 0.0;          // hswl: height of the fluid used for c0
  double dp = 0.0;
  double fluid_particle_mass = 0.0;     // rhop0 dp^dimensions
  double boundary_particle_mass = 0.0;  // rhop0 dp^dimensions

  std::array<double, 3> domain_min = {0, 0, 0};
  std::array<double, 3> domain_max = {0, 0, 0};
  std::array<bool, 3> periodic = {false, false, false};

  // Execution.
  std::string step_algorithm = "symplectic";       // StepAlgorithm: symplectic | verlet
  int verlet_steps = 40;                           // VerletSteps
  std::string kernel = "wendland";                 // Kernel: wendland | cubic
  std::string viscosity_treatment = "artificial";  // ViscoTreatment: artificial | laminar
  double viscosity = 0.01;                      // Visco: alpha (artificial) or nu (laminar, m2/s)
  double viscosity_boundary_factor = 1.0;       // ViscoBoundFactor
  std::string density_diffusion = "fourtakas";  // DensityDT: none | molteni | fourtakas
  double density_diffusion_value = 0.1;         // DensityDTvalue (delta)
  double time_max = 1.0;                        // TimeMax
  double time_out = 0.01;                       // TimeOut
  double dt_initial = 0.0;                      // DtIni (0: from the constraints)
  double dt_min = 0.0;                          // DtMin (0: 1e-5 of the initial CFL dt)
  double rhop_out_min = 700.0;                  // RhopOutMin
  double rhop_out_max = 1300.0;                 // RhopOutMax
  double gravity_ramp_time = 0.0;   // GravityRampTime: gravity ramped over this time (Adami 2012)
  double max_lost_fraction = 0.05;  // MaxLostFraction: stop when more particles are lost
  int dt_min_max_steps = 100;       // DtMinMaxSteps: stop after this many steps at DtMin in a row
  int cell_divisions = 2;           // CellDivisions: cell size = kernel support / this (1 or 2;
                                    // 2, cells of h, tests fewer candidates per particle)
  // Rigid bodies (cases with bodies.txt): RigidAlgorithm fixed (held in place), sph (moved by the
  // fluid, no contacts) or dem (fluid and DCDEM contacts); RigidSubstepsMax: DEM sub-steps per
  // fluid step at most (1: the contact time step joins the fluid's dt; solver/bodies/README.md).
  std::string rigid_algorithm = "dem";
  int rigid_substeps_max = 200;
  // Particle shifting (Lind et al. 2012; DualSPHysics names; solver/physics/sph/shifting.hpp):
  // Shifting none | nobound (no shift next to walls) | full; ShiftCoef (negative, DualSPHysics's
  // sign: delta r = ShiftCoef h |u| dt grad C); ShiftTFS, the free-surface threshold on div r
  // (negative: 1.5 in 2D, 2.75 in 3D; 0: no free-surface detection).
  std::string shifting = "none";
  double shift_coefficient = -2.0;
  double shift_free_surface_threshold = -1.0;
  // TensileCorrection: epsilon of Monaghan's artificial stress in the fluid-fluid pressure term
  // (Monaghan 2000; solver/physics/sph/tensile_correction.hpp); 0: off, 0.2 the usual value.
  double tensile_correction = 0.0;

  std::uint64_t fluid_count = 0;
  std::uint64_t boundary_count = 0;
};

// Text form; `source` names the file in error messages.
std::string format_case_parameters(const CaseParameters& parameters);
CaseParameters parse_case_parameters(const std::string& text, const std::string& source);

void write_case_parameters(const std::string& path, const CaseParameters& parameters);  // atomic
CaseParameters read_case_parameters(const std::string& path);

// Checks physical sense (dp > 0, domain non-empty, CFL in (0, 1], ...). Throws
// std::invalid_argument with a message naming the parameter and the fix.
void validate_case_parameters(const CaseParameters& parameters, const std::string& source);

}  // namespace scree::io
