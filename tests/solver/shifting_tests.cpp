// Particle shifting (solver/physics/sph/shifting.hpp) on the OpenMP backend: Shifting = none is the
// unshifted scheme, a uniform lattice does not shift, a jittered lattice relaxes toward uniform,
// and particles at a free surface (div r < ShiftTFS) or, with nobound, next to a wall do not
// move. The scenes carry a uniform velocity and rho0 everywhere: no pressure, no relative motion,
// so positions change only by translation and by the shift (which needs |u| > 0).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <vector>

#include "solver/backend/backend.hpp"
#include "solver/physics/kernels/wendland_c2.hpp"
#include "solver/physics/particle_kind.hpp"
#include "test_particles.hpp"

namespace {

using scree::ParticleState;
using scree::Vector3d;

ParticleState run(const scree::io::CaseParameters& parameters, const ParticleState& initial,
                  int steps) {
  const scree::SolverSettings settings = scree::make_solver_settings(parameters);
  auto backend = scree::make_openmp_backend(settings);
  backend->load(initial);
  double time = 0.0;
  for (int step = 0; step < steps; ++step) {
    const scree::StepReport report = backend->step(time, static_cast<std::uint64_t>(step));
    REQUIRE_FALSE(report.non_finite);
    time += report.time_step;
  }
  ParticleState final_state;
  backend->store(final_state);
  return final_state;
}

std::map<std::uint32_t, std::size_t> index_by_id(const ParticleState& state) {
  std::map<std::uint32_t, std::size_t> index;
  for (std::size_t i = 0; i < state.size(); ++i) index[state.id[i]] = i;
  return index;
}

// Uniform velocity and reference density: the fluid translates rigidly.
void set_uniform_flow(ParticleState& state, const scree::io::CaseParameters& parameters,
                      scree::Vector3f velocity) {
  for (std::size_t i = 0; i < state.size(); ++i) {
    state.velocity[i] = velocity;
    state.density[i] = static_cast<float>(parameters.reference_density);
  }
}

double wrapped(double difference, double period, bool periodic) {
  if (periodic) difference -= period * std::round(difference / period);
  return difference;
}

// Nearest-neighbour distances in the x-z plane (periodic images on periodic axes), N^2.
std::vector<double> nearest_distances(const ParticleState& state,
                                      const scree::io::CaseParameters& p) {
  const double period_x = p.domain_max[0] - p.domain_min[0];
  const double period_z = p.domain_max[2] - p.domain_min[2];
  std::vector<double> nearest(state.size(), 1e300);
  for (std::size_t i = 0; i < state.size(); ++i)
    for (std::size_t j = 0; j < state.size(); ++j) {
      if (i == j) continue;
      const double dx = wrapped(state.position[i].x - state.position[j].x, period_x, p.periodic[0]);
      const double dz = wrapped(state.position[i].z - state.position[j].z, period_z, p.periodic[2]);
      nearest[i] = std::min(nearest[i], std::sqrt(dx * dx + dz * dz));
    }
  return nearest;
}

double standard_deviation(const std::vector<double>& values) {
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double variance = 0.0;
  for (double v : values) variance += (v - mean) * (v - mean);
  return std::sqrt(variance / static_cast<double>(values.size()));
}

// div r_a = -sum_b (m_b/rho_b) r_ab . grad_a W_ab in the x-z plane, N^2, non-periodic.
std::vector<double> position_divergence(const ParticleState& state,
                                        const scree::io::CaseParameters& p) {
  const auto kernel =
      scree::WendlandC2Kernel::make(static_cast<float>(p.smoothing_length), p.dimensions);
  const double volume = std::pow(p.dp, p.dimensions);
  std::vector<double> divergence(state.size(), 0.0);
  for (std::size_t a = 0; a < state.size(); ++a)
    for (std::size_t b = 0; b < state.size(); ++b) {
      const double dx = state.position[a].x - state.position[b].x;
      const double dz = state.position[a].z - state.position[b].z;
      const double r2 = dx * dx + dz * dz;
      if (a == b || r2 >= 4.0 * p.smoothing_length * p.smoothing_length) continue;
      divergence[a] -=
          volume * r2 * kernel.gradient_over_distance(static_cast<float>(std::sqrt(r2)));
    }
  return divergence;
}

}  // namespace

TEST_CASE("Shifting none and a zero ShiftCoef give the unshifted scheme bit for bit",
          "[shifting]") {
  for (const char* algorithm : {"symplectic", "verlet"}) {
    scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
    parameters.step_algorithm = algorithm;
    parameters.viscosity_treatment = "laminar";
    parameters.viscosity = 1e-3;
    parameters.density_diffusion = "molteni";
    const ParticleState initial = scree::testing::lattice_fluid(parameters, 0.3, 5);
    const ParticleState plain = run(parameters, initial, 30);
    parameters.shifting = "full";
    parameters.shift_coefficient = 0.0;
    const ParticleState zero = run(parameters, initial, 30);
    INFO(algorithm);
    REQUIRE(plain.size() == zero.size());
    bool identical = true;
    for (std::size_t i = 0; i < plain.size(); ++i) {
      identical =
          identical && plain.id[i] == zero.id[i] && plain.position[i].x == zero.position[i].x &&
          plain.position[i].z == zero.position[i].z && plain.velocity[i].x == zero.velocity[i].x &&
          plain.velocity[i].z == zero.velocity[i].z && plain.density[i] == zero.density[i];
    }
    CHECK(identical);
    // With the usual coefficient the same run differs (the switch is live).
    parameters.shift_coefficient = -2.0;
    const ParticleState shifted = run(parameters, initial, 30);
    double largest = 0.0;
    const auto index = index_by_id(plain);
    for (std::size_t i = 0; i < shifted.size(); ++i) {
      const std::size_t j = index.at(shifted.id[i]);
      largest = std::max(largest, std::abs(shifted.position[i].x - plain.position[j].x));
    }
    CHECK(largest > 1e-6 * parameters.dp);
  }
}

TEST_CASE("a uniform lattice does not shift", "[shifting]") {
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
  parameters.shifting = "full";
  ParticleState initial = scree::testing::lattice_fluid(parameters, 0.0, 1);
  SECTION("at rest") {
    set_uniform_flow(initial, parameters, {0.0f, 0.0f, 0.0f});
    const ParticleState final_state = run(parameters, initial, 20);
    const auto index = index_by_id(initial);
    double largest = 0.0;
    for (std::size_t i = 0; i < final_state.size(); ++i) {
      const Vector3d& start = initial.position[index.at(final_state.id[i])];
      largest = std::max({largest, std::abs(final_state.position[i].x - start.x),
                          std::abs(final_state.position[i].z - start.z)});
    }
    CHECK(largest == 0.0);
  }
  SECTION("translating") {
    // Every particle moves by u t; grad C vanishes by symmetry, so the shift is round-off.
    const scree::Vector3f velocity{1.0f, 0.0f, 0.5f};
    set_uniform_flow(initial, parameters, velocity);
    const scree::SolverSettings settings = scree::make_solver_settings(parameters);
    auto backend = scree::make_openmp_backend(settings);
    backend->load(initial);
    double time = 0.0;
    for (std::uint64_t step = 0; step < 20; ++step) time += backend->step(time, step).time_step;
    ParticleState final_state;
    backend->store(final_state);
    const auto index = index_by_id(initial);
    double largest = 0.0;
    for (std::size_t i = 0; i < final_state.size(); ++i) {
      const Vector3d& start = initial.position[index.at(final_state.id[i])];
      largest = std::max(
          {largest,
           std::abs(wrapped(final_state.position[i].x - start.x - velocity.x * time, 0.2, true)),
           std::abs(wrapped(final_state.position[i].z - start.z - velocity.z * time, 0.2, true))});
    }
    INFO("largest deviation from u t: " << largest / parameters.dp << " dp");
    CHECK(largest < 1e-5 * parameters.dp);
  }
}

TEST_CASE("a jittered lattice relaxes toward uniform", "[shifting]") {
  for (const char* algorithm : {"symplectic", "verlet"}) {
    scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
    parameters.step_algorithm = algorithm;
    parameters.shifting = "full";
    ParticleState initial = scree::testing::lattice_fluid(parameters, 0.0, 1);
    std::uint64_t random_state = 11;
    for (auto& position : initial.position) {
      position.x += 0.2 * parameters.dp * (2.0 * scree::testing::uniform_number(random_state) - 1);
      position.z += 0.2 * parameters.dp * (2.0 * scree::testing::uniform_number(random_state) - 1);
    }
    set_uniform_flow(initial, parameters, {1.0f, 0.0f, 0.5f});
    const std::vector<double> before = nearest_distances(initial, parameters);
    const ParticleState final_state = run(parameters, initial, 200);
    const std::vector<double> after = nearest_distances(final_state, parameters);
    const double spread_before = standard_deviation(before);
    const double spread_after = standard_deviation(after);
    const double closest_before = *std::min_element(before.begin(), before.end());
    const double closest_after = *std::min_element(after.begin(), after.end());
    INFO(algorithm << ": nearest-neighbour spread " << spread_before / parameters.dp << " -> "
                   << spread_after / parameters.dp << " dp, closest "
                   << closest_before / parameters.dp << " -> " << closest_after / parameters.dp
                   << " dp");
    CHECK(spread_after < 0.5 * spread_before);
    CHECK(closest_after > closest_before);
  }
}

TEST_CASE("free-surface particles (div r < ShiftTFS) do not shift", "[shifting]") {
  // A free square of fluid (no walls, no periodicity) translating: one step with and without
  // shifting. The step's passes see the same rigidly moved lattice, so div r is that of the
  // initial lattice, and a particle that is not shifted ends bit for bit where the unshifted run
  // puts it.
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, false);
  parameters.domain_min = {-0.1, 0.0, -0.1};
  parameters.domain_max = {0.3, 0.0, 0.3};
  // The lattice (i + 1/2) dp of [0, 0.2]^2 inside the larger domain.
  ParticleState square =
      scree::testing::lattice_fluid(scree::testing::box_parameters(2, 0.2, 0.01, false), 0.0, 1);
  set_uniform_flow(square, parameters, {0.5f, 0.0f, 0.25f});
  const std::vector<double> divergence = position_divergence(square, parameters);
  const ParticleState plain = run(parameters, square, 1);

  SECTION("with ShiftTFS = 1.5, the surface layer stays, the layers below move") {
    parameters.shifting = "full";
    parameters.shift_free_surface_threshold = 1.5;
    const ParticleState shifted = run(parameters, square, 1);
    const auto plain_index = index_by_id(plain);
    const auto square_index = index_by_id(square);
    std::size_t surface = 0, moved_surface = 0, interior_moved = 0;
    for (std::size_t i = 0; i < shifted.size(); ++i) {
      const std::size_t j = plain_index.at(shifted.id[i]);
      const double div = divergence[square_index.at(shifted.id[i])];
      const bool same = shifted.position[i].x == plain.position[j].x &&
                        shifted.position[i].z == plain.position[j].z;
      if (div < 1.5 - 0.05) {
        ++surface;
        if (!same) ++moved_surface;
      } else if (div > 1.5 + 0.05 && !same) {
        ++interior_moved;
      }
    }
    INFO(surface << " surface particles, " << interior_moved << " shifted below the surface");
    CHECK(surface >= 4 * 19);  // the outer ring at least
    CHECK(moved_surface == 0);
    CHECK(interior_moved > 0);
  }
  SECTION("without free-surface detection (ShiftTFS = 0) the surface does shift") {
    parameters.shifting = "full";
    parameters.shift_free_surface_threshold = 0.0;
    const ParticleState shifted = run(parameters, square, 1);
    const auto plain_index = index_by_id(plain);
    const auto square_index = index_by_id(square);
    std::size_t moved_surface = 0;
    for (std::size_t i = 0; i < shifted.size(); ++i) {
      const std::size_t j = plain_index.at(shifted.id[i]);
      if (divergence[square_index.at(shifted.id[i])] < 1.45 &&
          shifted.position[i].x != plain.position[j].x)
        ++moved_surface;
    }
    CHECK(moved_surface > 0);
  }
}

TEST_CASE("with Shifting = nobound, particles next to a wall do not shift", "[shifting]") {
  // The free square of the free-surface test standing on three wall rows.
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, false);
  parameters.domain_min = {-0.1, 0.0, -0.1};
  parameters.domain_max = {0.3, 0.0, 0.3};
  ParticleState square =
      scree::testing::lattice_fluid(scree::testing::box_parameters(2, 0.2, 0.01, false), 0.0, 1);
  set_uniform_flow(square, parameters, {0.5f, 0.0f, 0.0f});
  const double dp = parameters.dp;
  for (std::size_t i = 0; i < square.size(); ++i) {
    if (square.position[i].z < 3 * dp) {
      square.kind[i] = scree::make_particle_kind(scree::ParticleType::boundary);
      square.velocity[i] = {0.0f, 0.0f, 0.0f};
    }
  }
  parameters.shift_free_surface_threshold = 0.0;
  const ParticleState plain = run(parameters, square, 1);
  parameters.shifting = "nobound";
  const ParticleState nobound = run(parameters, square, 1);
  parameters.shifting = "full";
  const ParticleState full = run(parameters, square, 1);
  const auto plain_index = index_by_id(plain);
  const auto full_index = index_by_id(full);
  const double support = 2.0 * parameters.smoothing_length;
  std::size_t near_wall = 0, near_wall_moved = 0, near_wall_moved_full = 0;
  for (std::size_t i = 0; i < nobound.size(); ++i) {
    if (!scree::is_fluid(nobound.kind[i])) continue;
    const std::size_t j = plain_index.at(nobound.id[i]);
    const std::size_t k = full_index.at(nobound.id[i]);
    // Wall rows end at z = 2.5 dp; within the support of the top row (with margin).
    if (plain.position[j].z > 2.5 * dp + support - 0.1 * dp) continue;
    ++near_wall;
    if (nobound.position[i].x != plain.position[j].x ||
        nobound.position[i].z != plain.position[j].z)
      ++near_wall_moved;
    if (full.position[k].x != plain.position[j].x || full.position[k].z != plain.position[j].z)
      ++near_wall_moved_full;
  }
  INFO(near_wall << " fluid particles within the support of the wall");
  CHECK(near_wall > 0);
  CHECK(near_wall_moved == 0);
  CHECK(near_wall_moved_full > 0);
}

TEST_CASE("Shifting parameters: parsing, checks and resolved defaults", "[shifting]") {
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
  parameters.shifting = "nobound";
  parameters.shift_coefficient = -3.0;
  parameters.shift_free_surface_threshold = 1.25;
  const scree::io::CaseParameters read = scree::io::parse_case_parameters(
      scree::io::format_case_parameters(parameters), "parameters.txt");
  CHECK(read.shifting == "nobound");
  CHECK(read.shift_coefficient == -3.0);
  CHECK(read.shift_free_surface_threshold == 1.25);
  const scree::SolverSettings settings = scree::make_solver_settings(read);
  CHECK(settings.model.shifting.mode == scree::ShiftingMode::nobound);
  CHECK(settings.model.shifting.free_surface_threshold == 1.25f);
  CHECK(settings.model.shifting.maximum_distance == Approx(0.1 * parameters.dp));

  // Absent keys: no shifting; a negative ShiftTFS resolves to 1.5 (2D) or 2.75 (3D).
  const scree::io::CaseParameters plain = scree::testing::box_parameters(2, 0.2, 0.01, true);
  CHECK(plain.shifting == "none");
  CHECK(scree::make_solver_settings(plain).model.shifting.mode == scree::ShiftingMode::none);
  CHECK(scree::make_solver_settings(plain).model.shifting.free_surface_threshold == 1.5f);
  const scree::io::CaseParameters cube = scree::testing::box_parameters(3, 0.12, 0.01, true);
  CHECK(scree::make_solver_settings(cube).model.shifting.free_surface_threshold == 2.75f);

  scree::io::CaseParameters bad = parameters;
  bad.shifting = "always";
  CHECK_THROWS_WITH(scree::io::validate_case_parameters(bad, "p"),
                    Catch::Contains("not none, nobound or full"));
  bad = parameters;
  bad.shift_coefficient = 2.0;
  CHECK_THROWS_WITH(scree::io::validate_case_parameters(bad, "p"),
                    Catch::Contains("ShiftCoef must not be positive"));
  bad = parameters;
  bad.shift_free_surface_threshold = 2.0;
  CHECK_THROWS_WITH(scree::io::validate_case_parameters(bad, "p"),
                    Catch::Contains("ShiftTFS must be below"));
}
