// MpiRankExchange on three ranks (ctest runs this program under mpiexec -np 3 --oversubscribe):
// the parts and halos of a line of particles, migration with the contact springs of a body
// particle, periodic halos, the same bits on every rank from the sums, the gathers for frames,
// the combined step report and the rebalancing of uneven parts.
#define CATCH_CONFIG_RUNNER
#include <mpi.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstring>
#include <set>
#include <vector>

#include "solver/distributed/mpi_rank_exchange.hpp"
#include "solver/physics/particle_kind.hpp"

using scree::CellGrid;
using scree::ContactRecord;
using scree::kContactCapacity;
using scree::MemberSprings;
using scree::ParticleState;
using scree::ParticleType;
using scree::distributed::MpiRankExchange;

namespace {

constexpr int kRanks = 3;
constexpr double kHaloWidth = 0.22;
constexpr std::uint32_t kBodyId = 15;  // the one body particle (member 0)

// 30 layers of 0.1 m along x (y and z: one cell).
CellGrid line_grid(bool periodic) {
  CellGrid grid{};
  grid.origin = {0.0, 0.0, 0.0};
  grid.cell_size = {0.1, 1.0, 1.0};
  grid.inverse_cell_size = {10.0, 1.0, 1.0};
  grid.counts[0] = 30;
  grid.counts[1] = 1;
  grid.counts[2] = 1;
  grid.periodic[0] = periodic;
  grid.period = {3.0, 1.0, 1.0};
  return grid;
}

// Particle k at x = 0.05 + 0.1 k, one per layer: wall particles, but particle 15 belongs to a
// body.
ParticleState line_of_particles() {
  ParticleState state;
  state.resize(30, false);
  for (std::uint32_t k = 0; k < 30; ++k) {
    state.id[k] = k;
    // Wall and body particles weigh alike in the balance (a fluid one counts as kFluidCost).
    state.kind[k] =
        scree::make_particle_kind(k == kBodyId ? ParticleType::body : ParticleType::boundary, 0);
    state.position[k] = {0.05 + 0.1 * k, 0.5, 0.5};
    state.velocity[k] = {static_cast<float>(k), 0.0f, 0.0f};
    state.density[k] = 1000.0f + static_cast<float>(k);
  }
  return state;
}

std::set<std::uint32_t> ids(const ParticleState& state, const std::vector<std::uint8_t>& halo,
                            bool in_halo) {
  std::set<std::uint32_t> selected;
  for (std::size_t i = 0; i < state.size(); ++i)
    if ((halo[i] != 0) == in_halo) selected.insert(state.id[i]);
  return selected;
}

int this_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

}  // namespace

TEST_CASE("parts, halos and migrants with their springs", "[distributed][mpi]") {
  MpiRankExchange exchange(MPI_COMM_WORLD, line_grid(false), kHaloWidth);
  REQUIRE(exchange.rank_count() == kRanks);
  const int rank = exchange.rank();
  ParticleState state = exchange.select_part(line_of_particles());
  // Equal counts: slabs [0, 1), [1, 2), [2, 3).
  REQUIRE(state.size() == 10);
  for (std::size_t i = 0; i < state.size(); ++i) CHECK(state.id[i] / 10 == std::uint32_t(rank));

  std::vector<ContactRecord> springs(kContactCapacity);
  MemberSprings member_springs{springs.data(), kBodyId, 1};
  std::vector<std::uint8_t> halo(state.size(), 0), drop(state.size(), 0);
  exchange.exchange(state, halo, drop, member_springs);
  const std::set<std::uint32_t> expected_halo[kRanks] = {{10, 11}, {8, 9, 20, 21}, {18, 19}};
  CHECK(ids(state, halo, true) == expected_halo[rank]);
  CHECK(ids(state, halo, false).size() == 10);
  // A halo copy carries the owner's state.
  for (std::size_t i = 0; i < state.size(); ++i) {
    CHECK(state.density[i] == 1000.0f + static_cast<float>(state.id[i]));
    CHECK(state.velocity[i].x == static_cast<float>(state.id[i]));
  }

  // The body particle moves from rank 1 into rank 2's slab with a spring, and particle 3 is
  // flagged for removal on rank 0.
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (halo[i] != 0) continue;
    if (state.id[i] == kBodyId) {
      state.position[i].x = 2.05;
      springs[0] = {42u, 1e-4f, 2e-4f, 3e-4f};
    }
    if (state.id[i] == 3) drop[i] = 1;
  }
  drop.resize(state.size(), 0);
  exchange.exchange(state, halo, drop, member_springs);
  const std::set<std::uint32_t> owned = ids(state, halo, false);
  CHECK(owned.count(kBodyId) == (rank == 2 ? 1u : 0u));
  CHECK(owned.count(3) == 0);
  CHECK(owned.size() == std::size_t(rank == 0 ? 9 : (rank == 1 ? 9 : 11)));
  if (rank == 2) {
    CHECK(springs[0].partner == 42u);
    CHECK(springs[0].spring_y == 2e-4f);
  }
  // Now near rank 2's lower boundary, rank 1 sees it in its halo.
  CHECK(ids(state, halo, true).count(kBodyId) == (rank == 1 ? 1u : 0u));

  // Frames: every rank's owned particles on rank 0, none doubled, the halo left out.
  ParticleState mine = scree::without_flagged(state, halo);
  exchange.gather_particles(mine);
  if (rank == 0) {
    REQUIRE(mine.size() == 29);
    std::set<std::uint32_t> all(mine.id.begin(), mine.id.end());
    CHECK(all.size() == 29);
    CHECK(all.count(3) == 0);
  } else {
    CHECK(mine.size() == 0);
  }
  // Springs for frames: from the owner (rank 2), on rank 0.
  std::vector<ContactRecord> gathered = springs;  // only rank 2 holds the moved spring
  exchange.gather_springs(gathered, {static_cast<std::uint8_t>(rank == 2 ? 1 : 0)});
  if (rank == 0) CHECK(gathered[0].partner == 42u);
}

TEST_CASE("a share of the particles per rank gives the parts of the whole", "[distributed][mpi]") {
  for (const bool verlet : {false, true}) {
    MpiRankExchange whole(MPI_COMM_WORLD, line_grid(false), kHaloWidth);
    MpiRankExchange shared(MPI_COMM_WORLD, line_grid(false), kHaloWidth);
    const int rank = whole.rank();
    ParticleState all = line_of_particles();
    if (verlet) {
      all.previous_velocity = all.velocity;
      all.previous_density = all.density;
    }
    const ParticleState part = whole.select_part(all);
    // Rank 0 holds particles 0, 3, 6, ..., rank 1 the ones after them; rank 2 none (as when a
    // frame has fewer parts than there are ranks).
    std::vector<std::uint8_t> elsewhere(all.size());
    for (std::uint32_t k = 0; k < all.size(); ++k)
      elsewhere[k] = rank == 2 || static_cast<int>(k % 2) != rank;
    const ParticleState share = scree::without_flagged(all, elsewhere);
    const ParticleState selected = shared.select_share(share);
    for (int r = 1; r < kRanks; ++r)
      CHECK(shared.decomposition().lower_bound(r) == whole.decomposition().lower_bound(r));
    const std::vector<std::uint8_t> none(selected.size(), 0);
    CHECK(ids(selected, none, false) ==
          ids(part, std::vector<std::uint8_t>(part.size(), 0), false));
    REQUIRE(selected.previous_velocity.size() == (verlet ? selected.size() : 0));
    for (std::size_t i = 0; i < selected.size(); ++i) {
      CHECK(selected.velocity[i].x == static_cast<float>(selected.id[i]));
      CHECK(selected.density[i] == 1000.0f + static_cast<float>(selected.id[i]));
      if (verlet) CHECK(selected.previous_density[i] == selected.density[i]);
    }
    // The distribution is not the run's traffic.
    CHECK(shared.describe().find(" 0 particles changed rank") != std::string::npos);
  }
}

TEST_CASE("halos reach through a periodic boundary", "[distributed][mpi]") {
  MpiRankExchange exchange(MPI_COMM_WORLD, line_grid(true), kHaloWidth);
  const int rank = exchange.rank();
  ParticleState state = exchange.select_part(line_of_particles());
  std::vector<std::uint8_t> halo(state.size(), 0), drop(state.size(), 0);
  exchange.exchange(state, halo, drop, {});
  const std::set<std::uint32_t> expected_halo[kRanks] = {
      {10, 11, 28, 29}, {8, 9, 20, 21}, {18, 19, 0, 1}};
  CHECK(ids(state, halo, true) == expected_halo[rank]);
}

TEST_CASE("sums give every rank the same bits; maxima and minima combine", "[distributed][mpi]") {
  MpiRankExchange exchange(MPI_COMM_WORLD, line_grid(false), kHaloWidth);
  const int rank = exchange.rank();
  // Terms whose sum depends on the order of addition.
  double values[3] = {rank == 0 ? 1.0 : 1e-16, 0.1 * (rank + 1), -0.3 + 1e-17 * rank};
  exchange.sum(values, 3);
  double all[3 * kRanks];
  MPI_Allgather(values, 3, MPI_DOUBLE, all, 3, MPI_DOUBLE, MPI_COMM_WORLD);
  for (int r = 1; r < kRanks; ++r) CHECK(std::memcmp(all, all + 3 * r, 3 * sizeof(double)) == 0);
  CHECK(values[1] == Approx(0.6));
  double largest = rank, smallest = rank;
  exchange.maximum(&largest, 1);
  exchange.minimum(&smallest, 1);
  CHECK(largest == kRanks - 1);
  CHECK(smallest == 0.0);
}

TEST_CASE("a step report combines the ranks' lost and non-finite particles", "[distributed][mpi]") {
  MpiRankExchange exchange(MPI_COMM_WORLD, line_grid(false), kHaloWidth);
  const int rank = exchange.rank();
  scree::StepReport report;
  report.contact_overflow = static_cast<std::uint64_t>(rank);
  if (rank >= 1) {
    scree::LostParticle lost;
    lost.id = 100u + static_cast<std::uint32_t>(rank);
    report.lost.push_back(lost);
    report.non_finite = true;
    report.non_finite_id = 200u + static_cast<std::uint32_t>(rank);
    report.non_finite_what = "velocity is NaN on rank " + std::to_string(rank);
  }
  exchange.combine_report(report);
  REQUIRE(report.lost.size() == 2);
  CHECK(report.lost[0].id == 101u);
  CHECK(report.lost[1].id == 102u);
  CHECK(report.contact_overflow == 3u);
  CHECK(report.non_finite);
  CHECK(report.non_finite_id == 201u);  // the lowest rank's
  CHECK(report.non_finite_what == "velocity is NaN on rank 1");
}

// The CUDA backend hands exchange() only the particles outside interior(); the interior ones plus
// that result must be what the whole state gives.
TEST_CASE("an exchange of the particles outside the interior gives the whole exchange's result",
          "[distributed][mpi]") {
  for (const bool periodic : {false, true}) {
    MpiRankExchange whole(MPI_COMM_WORLD, line_grid(periodic), kHaloWidth);
    MpiRankExchange outside(MPI_COMM_WORLD, line_grid(periodic), kHaloWidth);
    const int rank = whole.rank();
    CHECK(whole.host_rank() == rank);  // one host
    ParticleState state = whole.select_part(line_of_particles());
    outside.select_part(line_of_particles());
    // Particle 14 moves to rank 0's slab, 25 to the middle of rank 2's slab.
    for (std::size_t i = 0; i < state.size(); ++i) {
      if (state.id[i] == 14) state.position[i].x = 0.55;
      if (state.id[i] == 25) state.position[i].x = 2.45;
    }
    const scree::ExchangeInterior interior = outside.interior();
    CHECK(interior.axis == 0);
    CHECK_FALSE(interior.everything);
    ParticleState inside, rest;
    for (std::size_t i = 0; i < state.size(); ++i) {
      const double x = state.position[i].x;
      ParticleState& target = x >= interior.lower && x < interior.upper ? inside : rest;
      target.id.push_back(state.id[i]);
      target.kind.push_back(state.kind[i]);
      target.position.push_back(state.position[i]);
      target.velocity.push_back(state.velocity[i]);
      target.density.push_back(state.density[i]);
    }
    CHECK(inside.size() > 0);
    std::vector<std::uint8_t> halo(state.size(), 0), drop(state.size(), 0);
    whole.exchange(state, halo, drop, {});
    std::vector<std::uint8_t> rest_halo(rest.size(), 0), rest_drop(rest.size(), 0);
    outside.exchange(rest, rest_halo, rest_drop, {});
    std::set<std::uint32_t> owned = ids(rest, rest_halo, false);
    owned.insert(inside.id.begin(), inside.id.end());
    CHECK(owned.size() == inside.size() + ids(rest, rest_halo, false).size());
    CHECK(owned == ids(state, halo, false));
    CHECK(ids(rest, rest_halo, true) == ids(state, halo, true));
    // The exchange that may cut again (the kRebalanceInterval-th) asks for every particle.
    for (int step = 2; step < MpiRankExchange::kRebalanceInterval; ++step) {
      CHECK_FALSE(outside.interior().everything);
      std::vector<std::uint8_t> none(rest.size(), 0);
      outside.exchange(rest, rest_halo, none, {});
    }
    CHECK(outside.interior().everything);
  }
}

TEST_CASE("uneven parts are cut again", "[distributed][mpi]") {
  MpiRankExchange exchange(MPI_COMM_WORLD, line_grid(false), kHaloWidth);
  const int rank = exchange.rank();
  ParticleState state = exchange.select_part(line_of_particles());
  // Everything moves into the last third of the domain, spread over its ten layers.
  for (std::size_t i = 0; i < state.size(); ++i)
    state.position[i].x = 2.01 + 0.1 * (state.id[i] % 10) + 0.003 * (state.id[i] / 10);
  std::vector<std::uint8_t> halo(state.size(), 0), drop(state.size(), 0);
  exchange.exchange(state, halo, drop, {});
  CHECK(ids(state, halo, false).size() == std::size_t(rank == 2 ? 30 : 0));
  for (int step = 1; step <= MpiRankExchange::kRebalanceInterval; ++step) {
    drop.assign(state.size(), 0);
    exchange.exchange(state, halo, drop, {});
  }
  CHECK(exchange.rebalance_count() == 1);
  const std::size_t owned = ids(state, halo, false).size();
  CHECK(owned >= 9);
  CHECK(owned <= 12);
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  // Every rank runs and reports the same assertions; the exit code is the worst rank's.
  Catch::Session session;
  int failed = session.run(argc, argv);
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return failed;
}
