#include "dem_scene.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "solver/app/state_frames.hpp"
#include "solver/backend/backend_factory.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::testing {

namespace {

std::vector<Vector3d> lattice_points(const LatticeBox& box, double dp) {
  std::vector<Vector3d> points;
  const auto first = [&](double value) { return static_cast<long>(std::ceil(value / dp - 1e-9)); };
  const auto last = [&](double value) { return static_cast<long>(std::floor(value / dp + 1e-9)); };
  for (long k = first(box.min.z); k <= last(box.max.z); ++k)
    for (long j = first(box.min.y); j <= last(box.max.y); ++j)
      for (long i = first(box.min.x); i <= last(box.max.x); ++i)
        points.push_back({i * dp, j * dp, k * dp});
  return points;
}

}  // namespace

io::MaterialRecord seed_material(const std::string& name, double friction) {
  io::MaterialRecord material;
  material.name = name;
  material.kinetic_friction = friction;
  material.static_friction = friction;
  if (name == "steel") {
    material.young_modulus = 200e9, material.poisson_ratio = 0.30, material.restitution = 0.85;
    material.density = 7850;
  } else if (name == "aluminium") {
    material.young_modulus = 65e9, material.poisson_ratio = 0.33, material.restitution = 0.75;
    material.density = 2700;
  } else if (name == "lead") {
    material.young_modulus = 16e9, material.poisson_ratio = 0.42, material.restitution = 0.40;
    material.density = 11340;
  } else {  // granite
    material.young_modulus = 50e9, material.poisson_ratio = 0.25, material.restitution = 0.6;
    material.density = 2650;
  }
  return material;
}

DemSceneBuilder::DemSceneBuilder(double dp, const Vector3d& domain_min, const Vector3d& domain_max)
    : dp_(dp) {
  io::CaseParameters& p = parameters_;
  p.name = "dem_scene";
  p.dimensions = 3;
  p.dp = dp;
  p.hdp = 1.5;
  p.smoothing_length = 1.5 * dp;
  p.gravity = {0.0, 0.0, 0.0};
  p.speed_of_sound = 10.0;
  p.eos_b = p.speed_of_sound * p.speed_of_sound * p.reference_density / p.gamma;
  p.fluid_particle_mass = p.reference_density * dp * dp * dp;
  p.boundary_particle_mass = p.fluid_particle_mass;
  p.domain_min = {domain_min.x, domain_min.y, domain_min.z};
  p.domain_max = {domain_max.x, domain_max.y, domain_max.z};
  p.time_max = 1.0;
  p.time_out = 0.1;
  p.density_diffusion = "none";
}

void DemSceneBuilder::add_wall(const LatticeBox& box) {
  for (const Vector3d& point : lattice_points(box, dp_)) walls_.push_back(point);
}

void DemSceneBuilder::add_fluid(const LatticeBox& box, double surface_height,
                                const std::function<bool(const Vector3d&)>& excluded) {
  const io::CaseParameters& p = parameters_;
  for (const Vector3d& point : lattice_points(box, dp_)) {
    if (excluded && excluded(point)) continue;
    const double depth = surface_height - point.z;
    const double pressure = p.reference_density * std::fabs(p.gravity[2]) * depth;
    const double density = p.reference_density * std::pow(1.0 + pressure / p.eos_b, 1.0 / p.gamma);
    fluid_.push_back({point, static_cast<float>(density)});
  }
}

std::uint32_t DemSceneBuilder::add_body(const LatticeBox& box, const std::string& material,
                                        double density,
                                        const std::function<bool(const Vector3d&)>& inside,
                                        const Vector3d& shift) {
  std::vector<Vector3d> points;
  for (const Vector3d& point : lattice_points(box, dp_))
    if (!inside || inside(point)) points.push_back(point + shift);
  io::BodyRecord record;
  record.index = static_cast<std::uint32_t>(records_.size());
  record.name = "body" + std::to_string(record.index);
  record.material = material;
  record.density = density;
  record.particle_count = points.size();
  record.solid_point_count = points.size();
  const double point_mass = density * dp_ * dp_ * dp_;
  Vector3d centre{0, 0, 0};
  for (const Vector3d& point : points) centre += point;
  centre = (1.0 / static_cast<double>(points.size())) * centre;
  std::array<double, 9> inertia{};
  for (const Vector3d& point : points) {
    const Vector3d r = point - centre;
    const double r2 = dot(r, r);
    const double c[3] = {r.x, r.y, r.z};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        inertia[3 * a + b] += point_mass * ((a == b ? r2 : 0.0) - c[a] * c[b]);
  }
  record.particles.volume = points.size() * dp_ * dp_ * dp_;
  record.particles.mass = point_mass * static_cast<double>(points.size());
  record.particles.centre = {centre.x, centre.y, centre.z};
  record.particles.inertia = inertia;
  record.mesh = record.particles;
  record.mesh_file = "none";
  records_.push_back(record);
  bodies_.push_back(points);
  return record.index;
}

io::CaseData DemSceneBuilder::build() const {
  io::CaseData data;
  data.parameters = parameters_;
  std::size_t body_total = 0;
  for (const auto& body : bodies_) body_total += body.size();
  const std::size_t total = walls_.size() + body_total + fluid_.size();
  data.parameters.fluid_count = fluid_.size();
  data.parameters.boundary_count = walls_.size() + body_total;
  ParticleState state;
  state.resize(total, false);
  std::size_t i = 0;
  const auto put = [&](const Vector3d& position, std::uint32_t kind, float density) {
    state.id[i] = static_cast<std::uint32_t>(i);
    state.kind[i] = kind;
    state.position[i] = position;
    state.velocity[i] = {0.0f, 0.0f, 0.0f};
    state.density[i] = density;
    ++i;
  };
  const float rho0 = static_cast<float>(parameters_.reference_density);
  for (const Vector3d& wall : walls_) put(wall, make_particle_kind(ParticleType::boundary), rho0);
  for (std::uint32_t b = 0; b < bodies_.size(); ++b)
    for (const Vector3d& point : bodies_[b])
      put(point, make_particle_kind(ParticleType::body, b), rho0);
  for (const auto& [position, density] : fluid_)
    put(position, make_particle_kind(ParticleType::fluid), density);
  data.particles = frame_from_state(state, make_solver_settings(data.parameters));
  if (!records_.empty()) {
    io::BodyTable table;
    table.bodies = records_;
    data.bodies = table;
    data.materials = materials_;
  }
  return data;
}

SceneRun::SceneRun(const io::CaseData& data, int threads, const std::string& backend)
    : settings_(make_solver_settings(data.parameters)),
      system_(bodies::make_body_system(data)),
      backend_(backend == "cpu" ? make_openmp_backend(settings_)
                                : make_backend(backend, settings_)),
      initial_(state_from_frame(data.particles)) {
  omp_set_num_threads(threads);
}

void SceneRun::set_body_velocity(std::uint32_t body, const Vector3d& velocity,
                                 const Vector3d& angular_velocity) {
  system_.states[body].velocity = velocity;
  system_.states[body].angular_velocity = angular_velocity;
  // The particles start with the rigid velocity too.
  for (std::size_t i = 0; i < initial_.size(); ++i) {
    if (particle_type(initial_.kind[i]) != ParticleType::body ||
        particle_body_index(initial_.kind[i]) != body)
      continue;
    const Vector3d arm = initial_.position[i] - system_.states[body].centre;
    initial_.velocity[i] = to_float(velocity + cross(angular_velocity, arm));
  }
}

StepReport SceneRun::step() {
  if (!started_) {
    backend_->load_bodies(system_);
    backend_->load(initial_);
    started_ = true;
  }
  const StepReport report = backend_->step(time_, steps_);
  time_ += report.time_step;
  ++steps_;
  backend_->store_bodies(system_);
  return report;
}

ParticleState SceneRun::particles() const {
  ParticleState state;
  backend_->store(state);
  return state;
}

double tank_free_surface(const ParticleState& particles, double dp, double length) {
  double sum = 0.0;
  int columns = 0;
  for (const double x : {3 * dp, 4 * dp, (length - 4) * dp, (length - 3) * dp}) {
    double top = -1.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (particle_type(particles.kind[i]) != ParticleType::fluid) continue;
      if (std::fabs(particles.position[i].x - x) > 0.5 * dp) continue;
      top = std::max(top, particles.position[i].z);
    }
    sum += top + 0.5 * dp;
    ++columns;
  }
  return sum / columns;
}

}  // namespace scree::testing
