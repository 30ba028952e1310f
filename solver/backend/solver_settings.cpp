#include "solver/backend/solver_settings.hpp"

#include <cmath>
#include <stdexcept>

namespace scree {

namespace {

CellGrid make_cell_grid(const io::CaseParameters& p, double support) {
  CellGrid grid{};
  const double wanted_cell = support / p.cell_divisions;
  double* origin[3] = {&grid.origin.x, &grid.origin.y, &grid.origin.z};
  double* size[3] = {&grid.cell_size.x, &grid.cell_size.y, &grid.cell_size.z};
  double* inverse[3] = {&grid.inverse_cell_size.x, &grid.inverse_cell_size.y,
                        &grid.inverse_cell_size.z};
  double* period[3] = {&grid.period.x, &grid.period.y, &grid.period.z};
  for (int axis = 0; axis < 3; ++axis) {
    const double length = p.domain_max[axis] - p.domain_min[axis];
    *origin[axis] = p.domain_min[axis];
    *period[axis] = length;
    grid.periodic[axis] = p.periodic[axis];
    if (p.dimensions == 2 && axis == 1) {
      grid.counts[axis] = 1;
      *size[axis] = 1.0;
      *inverse[axis] = 0.0;
      grid.search_range[axis] = 0;
      continue;
    }
    int count;
    if (p.periodic[axis]) {
      // The period must hold a whole number of cells of at least the wanted size.
      count = static_cast<int>(std::floor(length / wanted_cell));
      if (count < 2 * p.cell_divisions + 1) {
        throw std::invalid_argument(std::string("periodic axis ") + "xyz"[axis] + " is " +
                                    std::to_string(length) + " m long, shorter than " +
                                    std::to_string(2 * p.cell_divisions + 1) +
                                    " cells of the kernel support (" + std::to_string(wanted_cell) +
                                    " m); lengthen the domain or reduce hdp/dp");
      }
      *size[axis] = length / count;
    } else {
      count = std::max(1, static_cast<int>(std::ceil(length / wanted_cell)));
      *size[axis] = wanted_cell;
    }
    grid.counts[axis] = count;
    *inverse[axis] = 1.0 / *size[axis];
    grid.search_range[axis] = p.cell_divisions;
  }
  const double cells = static_cast<double>(grid.counts[0]) * grid.counts[1] * grid.counts[2];
  if (cells > 2.0e9) {
    throw std::invalid_argument("the domain holds " + std::to_string(cells) +
                                " neighbour cells; shrink the domain to the region the flow uses");
  }
  return grid;
}

}  // namespace

SolverSettings make_solver_settings(const io::CaseParameters& p) {
  io::validate_case_parameters(p, "case parameters");
  SolverSettings settings;
  settings.dimensions = p.dimensions;
  settings.kernel = p.kernel == "cubic" ? KernelType::cubic_spline : KernelType::wendland_c2;
  settings.step_algorithm =
      p.step_algorithm == "verlet" ? StepAlgorithm::verlet : StepAlgorithm::symplectic;
  settings.verlet_steps = p.verlet_steps;
  settings.cfl_number = p.cfl_number;
  settings.smoothing_length = p.smoothing_length;
  settings.sound_speed = p.speed_of_sound;
  settings.dt_initial = p.dt_initial;
  settings.rhop_out_min = p.rhop_out_min;
  settings.rhop_out_max = p.rhop_out_max;
  settings.gravity_ramp_time = p.gravity_ramp_time;
  settings.domain_min = {p.domain_min[0], p.domain_min[1], p.domain_min[2]};
  settings.domain_max = {p.domain_max[0], p.domain_max[1], p.domain_max[2]};
  for (int axis = 0; axis < 3; ++axis) settings.periodic[axis] = p.periodic[axis];
  // DtMin default: a hundred-thousandth of the acoustic CFL step.
  settings.dt_min =
      p.dt_min > 0 ? p.dt_min : 1e-5 * p.cfl_number * p.smoothing_length / p.speed_of_sound;

  FluidModel& model = settings.model;
  const auto h = static_cast<float>(p.smoothing_length);
  model.smoothing_length = h;
  model.eta_squared = 0.01f * h * h;
  model.support_squared = 4.0f * h * h;
  model.equation_of_state =
      TaitEquationOfState::make(static_cast<float>(p.reference_density),
                                static_cast<float>(p.gamma), static_cast<float>(p.speed_of_sound));
  model.viscosity_treatment = p.viscosity_treatment == "laminar" ? ViscosityTreatment::laminar
                                                                 : ViscosityTreatment::artificial;
  model.viscosity = static_cast<float>(p.viscosity);
  model.viscosity_boundary_factor = static_cast<float>(p.viscosity_boundary_factor);
  model.fluid_particle_mass = static_cast<float>(p.fluid_particle_mass);
  model.boundary_particle_mass = static_cast<float>(p.boundary_particle_mass);
  model.gravity = {static_cast<float>(p.gravity[0]), static_cast<float>(p.gravity[1]),
                   static_cast<float>(p.gravity[2])};
  DensityDiffusionModel& diffusion = model.density_diffusion;
  diffusion.type = p.density_diffusion == "molteni"     ? DensityDiffusion::molteni
                   : p.density_diffusion == "fourtakas" ? DensityDiffusion::fourtakas
                                                        : DensityDiffusion::none;
  diffusion.coefficient =
      static_cast<float>(2.0 * p.density_diffusion_value * p.smoothing_length * p.speed_of_sound);
  diffusion.gravity = model.gravity;
  ShiftingModel& shifting = model.shifting;
  shifting.mode = p.shifting == "full"      ? ShiftingMode::full
                  : p.shifting == "nobound" ? ShiftingMode::nobound
                                            : ShiftingMode::none;
  shifting.coefficient = static_cast<float>(p.shift_coefficient);
  const double default_threshold = p.dimensions == 2 ? 1.5 : 2.75;
  shifting.free_surface_threshold = static_cast<float>(
      p.shift_free_surface_threshold < 0 ? default_threshold : p.shift_free_surface_threshold);
  shifting.interior_divergence = static_cast<float>(p.dimensions);
  shifting.maximum_distance = static_cast<float>(0.1 * p.dp);
  model.tensile_correction.epsilon = static_cast<float>(p.tensile_correction);
  model.tensile_correction.reference_distance = static_cast<float>(p.dp);

  settings.grid = make_cell_grid(p, 2.0 * p.smoothing_length);
  return settings;
}

Vector3f gravity_at(const SolverSettings& settings, double time) {
  const Vector3f& full = settings.model.gravity;
  if (settings.gravity_ramp_time <= 0 || time >= settings.gravity_ramp_time) return full;
  const double pi = 3.14159265358979323846;
  const double ramp = 0.5 * (std::sin((time / settings.gravity_ramp_time - 0.5) * pi) + 1.0);
  return static_cast<float>(ramp) * full;
}

}  // namespace scree
