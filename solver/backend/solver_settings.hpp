// Everything a backend needs to advance particles, resolved once from the case parameters.
#pragma once

#include <string>

#include "solver/io/case_parameters.hpp"
#include "solver/neighbors/cell_grid.hpp"
#include "solver/physics/sph/fluid_model.hpp"

namespace scree {

enum class KernelType { wendland_c2, cubic_spline };
enum class StepAlgorithm { symplectic, verlet };

struct SolverSettings {
  FluidModel model;  // gravity here is the full gravity; the time loop ramps it per step
  KernelType kernel = KernelType::wendland_c2;
  StepAlgorithm step_algorithm = StepAlgorithm::symplectic;
  int verlet_steps = 40;
  int dimensions = 3;
  double cfl_number = 0.2;
  double smoothing_length = 0.0;
  double sound_speed = 0.0;
  double dt_min = 0.0;
  double dt_initial = 0.0;
  double rhop_out_min = 700.0;
  double rhop_out_max = 1300.0;
  double gravity_ramp_time = 0.0;
  Vector3d domain_min{};
  Vector3d domain_max{};
  bool periodic[3] = {false, false, false};
  CellGrid grid{};
};

// Throws std::invalid_argument naming the parameter when the grid cannot be built (e.g. a periodic
// axis shorter than 2k+1 cells).
SolverSettings make_solver_settings(const io::CaseParameters& parameters);

// Gravity at time t: ramped as 0.5 (sin((t/T - 0.5) pi) + 1) over T (Adami et al. 2012, sec. 6).
Vector3f gravity_at(const SolverSettings& settings, double time);

}  // namespace scree
