// Monaghan's artificial stress (TensileCorrection; solver/physics/sph/tensile_correction.hpp):
// TensileCorrection = 0 is the plain scheme bit for bit, the term vanishes where both pressures
// are positive, a pair under tension is pushed apart harder than without it, and a periodic box
// under tension still conserves its momentum. The pair checks call the shared compute_fluid_rates
// directly on a small in-memory view; the runs use the OpenMP backend.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <vector>

#include "solver/backend/backend.hpp"
#include "solver/physics/kernels/wendland_c2.hpp"
#include "solver/physics/particle_kind.hpp"
#include "solver/physics/sph/fluid_rates.hpp"
#include "solver/physics/sph/tensile_correction.hpp"
#include "test_particles.hpp"

namespace {

using scree::ParticleState;
using scree::Vector3d;
using scree::Vector3f;

// The View of compute_fluid_rates over a ParticleState (P / rho^2 from the model's equation of
// state, as OpenmpBackend::compute_rates stores it).
struct StateView {
  const ParticleState& state;
  std::vector<float> pressure_terms;
  StateView(const ParticleState& s, const scree::FluidModel& model) : state(s) {
    for (float density : s.density)
      pressure_terms.push_back(model.equation_of_state.pressure(density) / (density * density));
  }
  Vector3d position(std::uint32_t i) const { return state.position[i]; }
  Vector3f velocity(std::uint32_t i) const { return state.velocity[i]; }
  float density(std::uint32_t i) const { return state.density[i]; }
  std::uint32_t kind(std::uint32_t i) const { return state.kind[i]; }
  float pressure_term(std::uint32_t i) const { return pressure_terms[i]; }
};

// Every particle is a candidate neighbour (the distance test picks the real ones); no periodicity.
struct AllParticlesWalker {
  std::uint32_t count;
  template <class Visit>
  void for_each_segment(const Vector3d&, Visit&& visit) const {
    visit(0u, count, Vector3d{0.0, 0.0, 0.0});
  }
};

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

bool identical(const ParticleState& a, const ParticleState& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.id[i] != b.id[i] || a.position[i].x != b.position[i].x ||
        a.position[i].z != b.position[i].z || a.velocity[i].x != b.velocity[i].x ||
        a.velocity[i].z != b.velocity[i].z || a.density[i] != b.density[i])
      return false;
  }
  return true;
}

double largest_position_difference(const ParticleState& a, const ParticleState& b) {
  std::map<std::uint32_t, std::size_t> index;
  for (std::size_t i = 0; i < b.size(); ++i) index[b.id[i]] = i;
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = index.at(a.id[i]);
    largest = std::max({largest, std::abs(a.position[i].x - b.position[j].x),
                        std::abs(a.position[i].z - b.position[j].z)});
  }
  return largest;
}

void set_density(ParticleState& state, double density) {
  for (float& d : state.density) d = static_cast<float>(density);
}

}  // namespace

TEST_CASE("TensileCorrection = 0 gives the plain scheme bit for bit", "[tensile]") {
  for (const char* algorithm : {"symplectic", "verlet"}) {
    INFO(algorithm);
    scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
    parameters.step_algorithm = algorithm;
    parameters.density_diffusion = "molteni";
    ParticleState initial = scree::testing::lattice_fluid(parameters, 0.3, 5);
    set_density(initial, 0.998 * parameters.reference_density);  // P < 0: the term would act
    // The key's default is off, and an explicit 0 is the same run.
    CHECK(scree::io::CaseParameters{}.tensile_correction == 0.0);
    const ParticleState plain = run(parameters, initial, 30);
    parameters.tensile_correction = 0.0;
    CHECK(identical(plain, run(parameters, initial, 30)));
    parameters.shifting = "full";
    const ParticleState shifted = run(parameters, initial, 30);
    // The switch is live: epsilon 0.2 changes the same run (with and without shifting).
    parameters.tensile_correction = 0.2;
    CHECK(largest_position_difference(run(parameters, initial, 30), shifted) >
          1e-6 * parameters.dp);
    parameters.shifting = "none";
    CHECK(largest_position_difference(run(parameters, initial, 30), plain) > 1e-6 * parameters.dp);
  }

  // The pass itself: compute_fluid_rates with the term compiled in and epsilon 0 equals the
  // plain pass for every particle of a jittered lattice under tension.
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.1, 0.01, false);
  ParticleState state = scree::testing::lattice_fluid(parameters, 0.3, 2);
  std::uint64_t random_state = 17;
  for (std::size_t i = 0; i < state.size(); ++i) {
    state.position[i].x +=
        0.2 * parameters.dp * (scree::testing::uniform_number(random_state) - 0.5);
    state.density[i] =
        static_cast<float>(parameters.reference_density *
                           (0.997 + 0.002 * scree::testing::uniform_number(random_state)));
  }
  scree::FluidModel model = scree::make_solver_settings(parameters).model;
  model.tensile_correction.epsilon = 0.0f;
  const auto kernel = scree::WendlandC2Kernel::make(static_cast<float>(parameters.smoothing_length),
                                                    parameters.dimensions);
  const StateView view(state, model);
  const AllParticlesWalker walker{static_cast<std::uint32_t>(state.size())};
  bool same = true;
  for (std::uint32_t a = 0; a < state.size(); ++a) {
    const scree::ParticleRates plain =
        scree::compute_fluid_rates<false, false>(a, view, walker, model, kernel);
    const scree::ParticleRates zero =
        scree::compute_fluid_rates<false, true>(a, view, walker, model, kernel);
    same = same && plain.acceleration.x == zero.acceleration.x &&
           plain.acceleration.z == zero.acceleration.z && plain.density_rate == zero.density_rate;
  }
  CHECK(same);
}

TEST_CASE("the artificial stress vanishes where both pressures are positive", "[tensile]") {
  // R_a = epsilon |P_a| / rho_a^2 for P_a < 0 only (Monaghan 2000).
  CHECK(scree::tensile_stress(0.2f, 3.0f) == 0.0f);
  CHECK(scree::tensile_stress(0.2f, 0.0f) == 0.0f);
  CHECK(scree::tensile_stress(0.2f, -3.0f) == Approx(0.6f));
  CHECK(scree::artificial_stress_term(0.2f, 1.3f, 2.0f, 5.0f) == 0.0f);
  // One partner under tension: f^4 R of that one.
  CHECK(scree::artificial_stress_term(0.2f, 1.3f, -2.0f, 5.0f) ==
        Approx(std::pow(1.3, 4) * 0.2 * 2.0));
  CHECK(scree::artificial_stress_term(0.2f, 0.5f, -2.0f, -1.0f) ==
        Approx(std::pow(0.5, 4) * 0.2 * 3.0));

  // A whole run at positive pressure (densities above rho0) with TensileCorrection 0.2 is the
  // plain run bit for bit.
  for (const char* algorithm : {"symplectic", "verlet"}) {
    INFO(algorithm);
    scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
    parameters.step_algorithm = algorithm;
    ParticleState initial = scree::testing::lattice_fluid(parameters, 0.05, 3);
    set_density(initial, 1.01 * parameters.reference_density);
    const ParticleState plain = run(parameters, initial, 20);
    for (float density : plain.density) REQUIRE(density > parameters.reference_density);
    parameters.tensile_correction = 0.2;
    CHECK(identical(plain, run(parameters, initial, 20)));
  }
}

TEST_CASE("a pair under tension is pushed apart harder than without the term", "[tensile]") {
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, false);
  const double dp = parameters.dp;
  const auto kernel = scree::WendlandC2Kernel::make(static_cast<float>(parameters.smoothing_length),
                                                    parameters.dimensions);
  for (const double separation : {0.5, 0.8, 1.0, 1.5}) {
    INFO("separation " << separation << " dp");
    ParticleState pair;
    for (std::uint32_t k = 0; k < 2; ++k) {
      pair.id.push_back(k);
      pair.kind.push_back(scree::make_particle_kind(scree::ParticleType::fluid));
      pair.position.push_back({0.1 + k * separation * dp, 0.0, 0.1});
      pair.velocity.push_back({0.0f, 0.0f, 0.0f});
      pair.density.push_back(static_cast<float>(0.995 * parameters.reference_density));
    }
    scree::FluidModel model = scree::make_solver_settings(parameters).model;
    model.tensile_correction.epsilon = 0.2f;
    const StateView view(pair, model);
    REQUIRE(view.pressure_terms[0] < 0.0f);
    const AllParticlesWalker walker{2};
    // Particle 0 sits at -x of particle 1: "apart" is -x for 0, +x for 1.
    const scree::ParticleRates plain0 =
        scree::compute_fluid_rates<false, false>(0, view, walker, model, kernel);
    const scree::ParticleRates tensile0 =
        scree::compute_fluid_rates<false, true>(0, view, walker, model, kernel);
    const scree::ParticleRates tensile1 =
        scree::compute_fluid_rates<false, true>(1, view, walker, model, kernel);
    // Without the term a pair at negative pressure attracts (the tensile instability's pull).
    CHECK(plain0.acceleration.x > 0.0f);
    const double extra = plain0.acceleration.x - tensile0.acceleration.x;  // along -x
    CHECK(extra > 0.0);
    CHECK(tensile1.acceleration.x == Approx(-tensile0.acceleration.x));  // still antisymmetric
    // The expected extra: -m f^4 (R_0 + R_1) (dW/dr) with f = W(r)/W(dp), grad along r_01 = -x.
    const float r = static_cast<float>(separation * dp);
    const double f = kernel.value(r) / kernel.value(static_cast<float>(dp));
    const double stress = 2.0 * 0.2 * -view.pressure_terms[0];
    const double expected = -parameters.fluid_particle_mass * std::pow(f, 4) * stress *
                            kernel.gradient_over_distance(r) * r;
    CHECK(extra == Approx(expected).epsilon(1e-4));
  }
}

TEST_CASE("a periodic box under tension conserves momentum with the term", "[tensile]") {
  for (const char* algorithm : {"symplectic", "verlet"}) {
    INFO(algorithm);
    scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
    parameters.step_algorithm = algorithm;
    parameters.tensile_correction = 0.2;
    parameters.density_diffusion = "molteni";
    ParticleState initial = scree::testing::lattice_fluid(parameters, 0.2, 7);
    std::uint64_t random_state = 23;
    for (float& density : initial.density)
      density = static_cast<float>(parameters.reference_density *
                                   (0.996 + 0.002 * scree::testing::uniform_number(random_state)));
    const ParticleState final_state = run(parameters, initial, 60);
    REQUIRE(final_state.size() == initial.size());
    const double mass = parameters.fluid_particle_mass;
    Vector3d before{0, 0, 0}, after{0, 0, 0};
    double scale = 0.0, change = 0.0;
    for (const auto& v : initial.velocity) {
      before += mass * scree::to_double(v);
      scale += mass * scree::norm(scree::to_double(v));
    }
    for (const auto& v : final_state.velocity) {
      after += mass * scree::to_double(v);
      change += mass * scree::norm(scree::to_double(v));
    }
    CHECK(std::abs(after.x - before.x) < 1e-5 * scale);
    CHECK(std::abs(after.z - before.z) < 1e-5 * scale);
    CHECK(std::abs(change - scale) > 1e-3 * scale);  // the flow evolved
  }
}

TEST_CASE("TensileCorrection: parsing and checks", "[tensile]") {
  scree::io::CaseParameters parameters = scree::testing::box_parameters(2, 0.2, 0.01, true);
  parameters.tensile_correction = 0.3;
  const scree::io::CaseParameters read = scree::io::parse_case_parameters(
      scree::io::format_case_parameters(parameters), "parameters.txt");
  CHECK(read.tensile_correction == 0.3);
  const scree::SolverSettings settings = scree::make_solver_settings(read);
  CHECK(settings.model.tensile_correction.epsilon == 0.3f);
  CHECK(settings.model.tensile_correction.reference_distance == static_cast<float>(parameters.dp));
  scree::io::CaseParameters bad = parameters;
  bad.tensile_correction = -0.1;
  CHECK_THROWS_WITH(scree::io::validate_case_parameters(bad, "p"),
                    Catch::Contains("TensileCorrection must be"));
}
