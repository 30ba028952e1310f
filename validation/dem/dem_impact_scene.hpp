// A sphere of particles hitting a wall of particles (the scene of tests/bodies/
// restitution_tests.cpp at any resolution and incidence), shared by the impact families and the
// stability map. The sphere is the lattice points within R = n dp of a lattice point, so it meets
// the wall with its single lowest particle: the particle contact has R* = dp/4 and m* = the
// sphere's mass, and E* = [2 (1 - nu^2) / E]^-1 against a wall of the same material.
#pragma once

#include "dem_scene.hpp"
#include "solver/physics/bodies/rigid_body_motion.hpp"

namespace scree::dem_validation {

struct SphereImpact {
  io::MaterialRecord material;
  double radius = 0.01;  // m
  int radius_cells = 5;  // R / dp
  Vector3d velocity{0.0, 0.0, -1.0};
  int substeps_max = 200;     // RigidSubstepsMax
  double sound_speed = 10.0;  // sets the fluid step 0.2 h / c0
  double max_time = 0.05;     // s; an impact not over by then is reported as not left
  int threads = 1;
};

struct ImpactOutcome {
  bool left = false;  // touched the wall and left it again
  RigidBodyState rebound;
  RigidBodyInertia inertia;
  double lever_arm = 0.0;     // centre to the lowest particle's centre
  double contact_time = 0.0;  // from first touch to the end of the overlap (step independent)
  double penetration = 0.0;   // deepest overlap of the lowest particle at a step's end, m
  double first_step = 0.0;    // the first step's dt
  double max_step = 0.0;      // the largest dt taken
  double min_substep = 0.0;   // the shortest DEM sub-step taken (dt / sub-steps)
  int substeps = 0;           // the most DEM sub-steps in one step
  unsigned long long steps = 0;
  std::size_t particles = 0;
  double simulated_time = 0.0;
  bool finite = true;
};

io::CaseData sphere_on_wall(const SphereImpact& impact);
ImpactOutcome run_sphere_impact(const SphereImpact& impact);

// Hertz's contact time of the particle contact: t_c = 2.868 (m*^2 / (R* E*^2 v))^{1/5}
// (../shared/reference/dem/hertz_normal_impact.md), R* = dp/4, wall of the same material.
double hertz_contact_time(const io::MaterialRecord& material, double mass, double dp, double speed);

// The materials of the families: the seed's table (dem_scene.hpp) and Chung & Ooi's Al2O3.
io::MaterialRecord alumina_material();

}  // namespace scree::dem_validation
