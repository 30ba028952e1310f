// The parameters of the weakly-compressible SPH model, in the form the per-particle functions use.
// Plain values only: cheap to copy to the GPU by value.
#pragma once

#include "solver/physics/eos/tait.hpp"
#include "solver/physics/sph/density_diffusion.hpp"
#include "solver/physics/sph/shifting.hpp"
#include "solver/physics/sph/tensile_correction.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

enum class ViscosityTreatment : int { artificial = 0, laminar = 1 };

struct FluidModel {
  TaitEquationOfState equation_of_state;
  DensityDiffusionModel density_diffusion;
  ShiftingModel shifting;  // applied by the integrators after the position update
  TensileCorrectionModel tensile_correction;  // fluid-fluid pressure term, with kTensile only
  ViscosityTreatment viscosity_treatment = ViscosityTreatment::artificial;
  float viscosity = 0.01f;                 // alpha (artificial) or nu0 in m^2/s (laminar)
  float viscosity_boundary_factor = 1.0f;  // ViscoBoundFactor: scales fluid-wall viscosity
  float smoothing_length = 0.0f;           // h
  float eta_squared = 0.0f;                // 0.01 h^2
  float support_squared = 0.0f;            // (2h)^2
  float fluid_particle_mass = 0.0f;
  float boundary_particle_mass = 0.0f;
  Vector3f gravity = {0.0f, 0.0f, -9.81f};  // current gravity (ramped by the time loop)
};

}  // namespace scree
