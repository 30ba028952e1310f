// Dry and wet scenes with rigid bodies built in memory for the body and contact tests: walls and
// bodies as lattice points, fluid optional, materials given, then run on the CPU backend.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solver/backend/backend.hpp"
#include "solver/bodies/body_system.hpp"
#include "solver/io/case_directory.hpp"

namespace scree::testing {

struct LatticeBox {
  Vector3d min;  // lattice points p = index * dp with min <= p <= max (per axis)
  Vector3d max;
};

class DemSceneBuilder {
 public:
  DemSceneBuilder(double dp, const Vector3d& domain_min, const Vector3d& domain_max);

  void set_gravity(const Vector3d& gravity) {
    parameters_.gravity = {gravity.x, gravity.y, gravity.z};
  }
  io::CaseParameters& parameters() { return parameters_; }
  io::MaterialTable& materials() { return materials_; }

  void add_wall(const LatticeBox& box);
  // Fluid at rest on the lattice of the box, hydrostatic density below `surface_height`.
  // Points where `excluded` holds (a body's place) are left out.
  void add_fluid(const LatticeBox& box, double surface_height,
                 const std::function<bool(const Vector3d&)>& excluded = {});
  // A body of the lattice points in the box for which `inside` holds (all when empty).
  std::uint32_t add_body(const LatticeBox& box, const std::string& material, double density,
                         const std::function<bool(const Vector3d&)>& inside = {},
                         const Vector3d& shift = {0, 0, 0});

  io::CaseData build() const;

 private:
  double dp_;
  io::CaseParameters parameters_;
  io::MaterialTable materials_;
  std::vector<Vector3d> walls_;
  std::vector<std::pair<Vector3d, float>> fluid_;  // position, density
  std::vector<std::vector<Vector3d>> bodies_;
  std::vector<io::BodyRecord> records_;
};

// The seed's DEM table (E, nu, e) with the usual densities; `friction` kinetic = static.
io::MaterialRecord seed_material(const std::string& name, double friction = 0.3);

// A run of a backend ("cpu" by default, or "gpu": backend_factory.hpp) on a scene, one step at a
// time.
class SceneRun {
 public:
  explicit SceneRun(const io::CaseData& data, int threads = 1, const std::string& backend = "cpu");
  // Sets the initial state of body b (before the first step).
  void set_body_velocity(std::uint32_t body, const Vector3d& velocity,
                         const Vector3d& angular_velocity = {0, 0, 0});
  StepReport step();
  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  const bodies::BodySystem& bodies() const { return system_; }  // as of the last step
  ParticleState particles() const;
  Backend& backend() { return *backend_; }
  const SolverSettings& settings() const { return settings_; }

 private:
  SolverSettings settings_;
  bodies::BodySystem system_;
  std::unique_ptr<Backend> backend_;
  ParticleState initial_;
  bool started_ = false;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
};

// Free-surface height of a tank with walls at x = 0 and x = `length` dp: the top fluid particle
// of the columns 3 and 4 dp from each x wall (away from a body in the middle), + dp/2, averaged.
double tank_free_surface(const ParticleState& particles, double dp, double length);

}  // namespace scree::testing
