// The CPU backend's candidate pre-filter (solver/backend/openmp/candidate_filter.hpp): it keeps
// exactly the pairs a brute-force N^2 search finds (periodic images included), also far from
// the origin where plain float coordinates would lose the distances, and the filtered pass gives
// the rates of the shared compute_fluid_rates up to round-off.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "solver/backend/openmp/candidate_filter.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/neighbors/counting_sort.hpp"
#include "solver/physics/kernels/wendland_c2.hpp"
#include "solver/physics/particle_kind.hpp"
#include "solver/physics/sph/fluid_rates.hpp"
#include "test_particles.hpp"

namespace {

using scree::Vector3d;
using scree::Vector3f;

// Cell-sorted particles at random positions (fluid and wall mixed) in a box whose lower corner
// sits at `offset` on every axis.
struct SortedParticles {
  scree::SolverSettings settings;
  std::vector<std::uint32_t> permutation, cell_begin, sorted_cell;
  std::vector<Vector3d> positions;
  std::vector<Vector3f> velocities;
  std::vector<float> densities, pressure_terms;
  std::vector<std::uint32_t> kinds;

  Vector3d position(std::uint32_t i) const { return positions[i]; }
  Vector3f velocity(std::uint32_t i) const { return velocities[i]; }
  float density(std::uint32_t i) const { return densities[i]; }
  float pressure_term(std::uint32_t i) const { return pressure_terms[i]; }
  std::uint32_t kind(std::uint32_t i) const { return kinds[i]; }
};

constexpr double kLength = 0.13;

SortedParticles make_particles(int dimensions, bool periodic, int cell_divisions, double offset,
                               std::size_t count = 700) {
  scree::io::CaseParameters parameters =
      scree::testing::box_parameters(dimensions, kLength, 0.01, periodic);
  parameters.cell_divisions = cell_divisions;
  SortedParticles sorted;
  sorted.settings = scree::make_solver_settings(parameters);
  scree::CellGrid& grid = sorted.settings.grid;
  grid.origin = grid.origin + Vector3d{offset, dimensions == 2 ? 0.0 : offset, offset};
  scree::FluidModel& model = sorted.settings.model;
  model.gravity = {0.0f, 0.0f, -9.81f};
  model.density_diffusion.type = scree::DensityDiffusion::fourtakas;
  model.density_diffusion.coefficient = 2.0f * 0.1f * model.smoothing_length * 10.0f;
  model.density_diffusion.gravity = model.gravity;

  std::uint64_t random_state = 777 + dimensions * 10 + cell_divisions + (periodic ? 100 : 0);
  std::vector<Vector3d> positions(count);
  std::vector<std::uint32_t> cells(count);
  for (std::size_t i = 0; i < count; ++i) {
    Vector3d& p = positions[i];
    p.x = grid.origin.x + kLength * scree::testing::uniform_number(random_state);
    p.y = dimensions == 2 ? 0.0
                          : grid.origin.y + kLength * scree::testing::uniform_number(random_state);
    p.z = grid.origin.z + kLength * scree::testing::uniform_number(random_state);
    cells[i] = grid.linear_index(grid.cell_of(p));
  }
  scree::counting_sort_by_cell(cells, grid.cell_count(), sorted.permutation, sorted.cell_begin);
  for (std::size_t j = 0; j < count; ++j) {
    const std::uint32_t original = sorted.permutation[j];
    sorted.positions.push_back(positions[original]);
    sorted.sorted_cell.push_back(cells[original]);
    auto component = [&] {
      return static_cast<float>(0.2 * (2.0 * scree::testing::uniform_number(random_state) - 1.0));
    };
    sorted.velocities.push_back({component(), dimensions == 2 ? 0.0f : component(), component()});
    const float density =
        static_cast<float>(1000.0 * (1.0 + 0.01 * scree::testing::uniform_number(random_state)));
    sorted.densities.push_back(density);
    sorted.pressure_terms.push_back(model.equation_of_state.pressure(density) /
                                    (density * density));
    const bool wall = scree::testing::uniform_number(random_state) < 0.3;
    sorted.kinds.push_back(scree::make_particle_kind(wall ? scree::ParticleType::boundary
                                                          : scree::ParticleType::fluid));
  }
  return sorted;
}

double minimum_image(double difference, double length, bool periodic) {
  if (!periodic) return difference;
  return difference - length * std::round(difference / length);
}

void check_filter(int dimensions, bool periodic, int cell_divisions, double offset) {
  INFO("dimensions " << dimensions << " periodic " << periodic << " divisions " << cell_divisions
                     << " offset " << offset);
  const SortedParticles particles = make_particles(dimensions, periodic, cell_divisions, offset);
  const scree::CellGrid& grid = particles.settings.grid;
  const scree::FluidModel& model = particles.settings.model;
  scree::CellLocalPositions local;
  local.refresh(particles.positions, particles.velocities, particles.densities,
                particles.pressure_terms, particles.kinds, particles.sorted_cell, grid);
  const scree::CellNeighbourWalker walker{grid, particles.cell_begin.data()};
  const double support_squared = model.support_squared;
  const std::size_t count = particles.positions.size();

  // The kept pairs against the brute-force search in double precision; pairs within 1e-4 of the
  // support (relative, squared) may fall either way.
  std::set<std::pair<std::uint32_t, std::uint32_t>> kept_pairs, brute, borderline;
  for (std::uint32_t a = 0; a < count; ++a) {
    const bool fluid_a = scree::is_fluid(particles.kinds[a]);
    walker.for_each_run(particles.positions[a], [&](std::uint32_t begin, std::uint32_t end,
                                                    const Vector3d& shift,
                                                    const scree::CellCoordinates& first) {
      const Vector3f base = scree::to_float(particles.positions[a] - shift -
                                            scree::CellLocalPositions::cell_origin(grid, first));
      for (std::uint32_t chunk = begin; chunk < end; chunk += scree::kCandidateChunk) {
        const std::uint32_t chunk_end =
            end - chunk > scree::kCandidateChunk ? chunk + scree::kCandidateChunk : end;
        scree::KeptCandidates kept;
        scree::filter_candidates(local, chunk, chunk_end, base, first.x,
                                 static_cast<float>(grid.cell_size.x), model.support_squared, a,
                                 fluid_a, kept);
        for (std::uint32_t k = 0; k < kept.count; ++k) {
          const bool inserted = kept_pairs.insert({a, kept.index[k]}).second;
          REQUIRE(inserted);  // no pair is kept twice
        }
      }
    });
    for (std::uint32_t b = 0; b < count; ++b) {
      if (a == b || (!fluid_a && !scree::is_fluid(particles.kinds[b]))) continue;
      const Vector3d& pa = particles.positions[a];
      const Vector3d& pb = particles.positions[b];
      const double dx = minimum_image(pa.x - pb.x, kLength, periodic);
      const double dy = minimum_image(pa.y - pb.y, kLength, periodic && dimensions == 3);
      const double dz = minimum_image(pa.z - pb.z, kLength, periodic);
      const double distance_squared = dx * dx + dy * dy + dz * dz;
      if (std::fabs(distance_squared - support_squared) < 1e-4 * support_squared) {
        borderline.insert({a, b});
      } else if (distance_squared < support_squared) {
        brute.insert({a, b});
      }
    }
  }
  REQUIRE(brute.size() > count);  // the test has real neighbours
  for (const auto& pair : brute) REQUIRE(kept_pairs.count(pair) == 1);
  for (const auto& pair : kept_pairs) {
    INFO("pair " << pair.first << " " << pair.second << " kinds " << particles.kinds[pair.first]
                 << " " << particles.kinds[pair.second] << " distance^2 / support^2 "
                 << scree::squared_norm(particles.positions[pair.first] -
                                        particles.positions[pair.second]) /
                        support_squared);
    REQUIRE((brute.count(pair) + borderline.count(pair)) == 1);
  }

  // The filtered pass against the shared gather (double-precision distances).
  const auto kernel = scree::WendlandC2Kernel::make(model.smoothing_length, dimensions);
  double largest_acceleration = 0.0, largest_density_rate = 0.0;
  std::vector<scree::ParticleRates> reference(count), filtered(count);
  for (std::uint32_t a = 0; a < count; ++a) {
    reference[a] = scree::compute_fluid_rates(a, particles, walker, model, kernel);
    filtered[a] = scree::compute_fluid_rates_filtered<false, false, scree::TaitExponent::seven>(
        a, particles, walker, local, model, kernel);
    largest_acceleration =
        std::fmax(largest_acceleration, scree::norm(reference[a].acceleration - model.gravity));
    largest_density_rate = std::fmax(largest_density_rate, std::fabs(reference[a].density_rate));
  }
  for (std::uint32_t a = 0; a < count; ++a) {
    REQUIRE(scree::norm(filtered[a].acceleration - reference[a].acceleration) <=
            1e-4 * largest_acceleration);
    REQUIRE(std::fabs(filtered[a].density_rate - reference[a].density_rate) <=
            1e-4 * largest_density_rate);
    REQUIRE(filtered[a].maximum_viscous_rate ==
            Approx(reference[a].maximum_viscous_rate).epsilon(1e-4).margin(1e-6));
  }
}

}  // namespace

TEST_CASE("candidate pre-filter keeps the brute-force pairs and the shared rates", "[neighbours]") {
  for (int dimensions : {2, 3})
    for (bool periodic : {false, true})
      for (int divisions : {1, 2})
        for (double offset : {0.0, 1.0e4}) check_filter(dimensions, periodic, divisions, offset);
}
