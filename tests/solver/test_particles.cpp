#include "test_particles.hpp"

#include <cmath>

#include "solver/physics/particle_kind.hpp"

namespace scree::testing {

double uniform_number(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

io::CaseParameters box_parameters(int dimensions, double length, double dp, bool periodic) {
  io::CaseParameters p;
  p.dimensions = dimensions;
  p.dp = dp;
  p.hdp = 2.0;
  p.smoothing_length = 2.0 * dp;
  p.gravity = {0.0, 0.0, 0.0};
  p.speed_of_sound = 10.0;
  p.eos_b = p.speed_of_sound * p.speed_of_sound * p.reference_density / p.gamma;
  p.fluid_particle_mass = p.reference_density * std::pow(dp, dimensions);
  p.boundary_particle_mass = p.fluid_particle_mass;
  p.domain_min = {0.0, 0.0, 0.0};
  p.domain_max = {length, dimensions == 2 ? 0.0 : length, length};
  p.periodic = {periodic, periodic && dimensions == 3, periodic};
  p.time_max = 1.0;
  p.time_out = 0.1;
  const auto per_axis = static_cast<std::uint64_t>(std::llround(length / dp));
  p.fluid_count = dimensions == 2 ? per_axis * per_axis : per_axis * per_axis * per_axis;
  return p;
}

ParticleState lattice_fluid(const io::CaseParameters& p, double velocity_amplitude,
                            std::uint32_t seed) {
  ParticleState state;
  const auto per_axis = static_cast<int>(std::llround((p.domain_max[0] - p.domain_min[0]) / p.dp));
  const int per_y = p.dimensions == 2 ? 1 : per_axis;
  std::uint64_t random_state = seed;
  std::uint32_t id = 0;
  for (int k = 0; k < per_axis; ++k)
    for (int j = 0; j < per_y; ++j)
      for (int i = 0; i < per_axis; ++i) {
        state.id.push_back(id++);
        state.kind.push_back(make_particle_kind(ParticleType::fluid));
        state.position.push_back(
            {(i + 0.5) * p.dp, p.dimensions == 2 ? 0.0 : (j + 0.5) * p.dp, (k + 0.5) * p.dp});
        auto random_component = [&] {
          return static_cast<float>(velocity_amplitude * (2.0 * uniform_number(random_state) - 1));
        };
        const float vx = random_component();
        const float vy = p.dimensions == 2 ? 0.0f : random_component();
        const float vz = random_component();
        state.velocity.push_back({vx, vy, vz});
        state.density.push_back(
            static_cast<float>(p.reference_density * (1.0 + 1e-3 * uniform_number(random_state))));
      }
  return state;
}

}  // namespace scree::testing
