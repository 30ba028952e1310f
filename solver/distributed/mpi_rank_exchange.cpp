#include "solver/distributed/mpi_rank_exchange.hpp"

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "solver/physics/dem/dem_model.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::distributed {

namespace {

// One particle on the wire (the Verlet fields travel only when the run has them).
struct PackedParticle {
  std::uint32_t id;
  std::uint32_t kind;
  Vector3d position;
  Vector3f velocity;
  float density;
  Vector3f previous_velocity;
  float previous_density;
};
static_assert(std::is_trivially_copyable_v<PackedParticle>);

// The springs of one body particle that changes rank.
struct PackedSprings {
  std::uint32_t member;
  ContactRecord records[kContactCapacity];
};
static_assert(std::is_trivially_copyable_v<PackedSprings>);

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string(what) + " failed: " + std::string(text, length));
}

int to_int(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("a rank's message exceeds 2 GiB; run on more ranks");
  return static_cast<int>(bytes);
}

// The offsets of consecutive blocks of `bytes[r]` bytes; returns their total.
std::size_t offsets_of(const std::vector<int>& bytes, std::vector<int>& offsets) {
  offsets.resize(bytes.size());
  std::size_t total = 0;
  for (std::size_t r = 0; r < bytes.size(); ++r) {
    offsets[r] = to_int(total);
    total += static_cast<std::size_t>(bytes[r]);
  }
  return total;
}

// Sends outgoing[r] to rank r, returns what every rank sent to this one (in rank order).
template <class T>
std::vector<T> all_to_all(MPI_Comm communicator, const std::vector<std::vector<T>>& outgoing) {
  const int ranks = static_cast<int>(outgoing.size());
  std::vector<int> send_bytes(ranks), receive_bytes(ranks), send_offsets, receive_offsets;
  for (int r = 0; r < ranks; ++r) send_bytes[r] = to_int(outgoing[r].size() * sizeof(T));
  const std::size_t total_send = offsets_of(send_bytes, send_offsets);
  check(MPI_Alltoall(send_bytes.data(), 1, MPI_INT, receive_bytes.data(), 1, MPI_INT, communicator),
        "MPI_Alltoall");
  const std::size_t total_receive = offsets_of(receive_bytes, receive_offsets);
  std::vector<unsigned char> send(total_send);
  for (int r = 0; r < ranks; ++r) {
    if (!outgoing[r].empty())
      std::memcpy(send.data() + send_offsets[r], outgoing[r].data(), send_bytes[r]);
  }
  std::vector<T> received(total_receive / sizeof(T));
  check(
      MPI_Alltoallv(send.data(), send_bytes.data(), send_offsets.data(), MPI_BYTE, received.data(),
                    receive_bytes.data(), receive_offsets.data(), MPI_BYTE, communicator),
      "MPI_Alltoallv");
  return received;
}

// Every rank's `local`, in rank order, on rank 0 (empty elsewhere).
template <class T>
std::vector<T> gather_on_root(MPI_Comm communicator, int ranks, const std::vector<T>& local) {
  const int bytes = to_int(local.size() * sizeof(T));
  std::vector<int> counts(ranks, 0), offsets;
  check(MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, communicator), "MPI_Gather");
  const std::size_t total = offsets_of(counts, offsets);  // zero counts off rank 0
  std::vector<T> all(total / sizeof(T));
  check(MPI_Gatherv(local.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(),
                    MPI_BYTE, 0, communicator),
        "MPI_Gatherv");
  return all;
}

// Every rank's `local`, in rank order, on every rank.
template <class T>
std::vector<T> gather_on_all(MPI_Comm communicator, int ranks, const std::vector<T>& local) {
  const int bytes = to_int(local.size() * sizeof(T));
  std::vector<int> counts(ranks), offsets;
  check(MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, communicator),
        "MPI_Allgather");
  const std::size_t total = offsets_of(counts, offsets);
  std::vector<T> all(total / sizeof(T));
  check(MPI_Allgatherv(local.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(),
                       MPI_BYTE, communicator),
        "MPI_Allgatherv");
  return all;
}

PackedParticle pack(const ParticleState& state, std::size_t i) {
  const bool previous = !state.previous_velocity.empty();
  return {state.id[i],
          state.kind[i],
          state.position[i],
          state.velocity[i],
          state.density[i],
          previous ? state.previous_velocity[i] : Vector3f{0.0f, 0.0f, 0.0f},
          previous ? state.previous_density[i] : 0.0f};
}

void append(ParticleState& state, const PackedParticle& p, bool verlet) {
  state.id.push_back(p.id);
  state.kind.push_back(p.kind);
  state.position.push_back(p.position);
  state.velocity.push_back(p.velocity);
  state.density.push_back(p.density);
  if (verlet) {
    state.previous_velocity.push_back(p.previous_velocity);
    state.previous_density.push_back(p.previous_density);
  }
}

// What a particle weighs in the balance: a fluid particle walks its neighbours in every pass; most
// wall particles have no fluid near and skip the walk.
std::uint64_t cost_of(std::uint32_t kind) {
  return is_fluid(kind) ? MpiRankExchange::kFluidCost : 1;
}

}  // namespace

MpiRankExchange::MpiRankExchange(MPI_Comm communicator, const CellGrid& grid, double halo_width)
    : communicator_(communicator), halo_width_(halo_width) {
  check(MPI_Comm_rank(communicator_, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(communicator_, &rank_count_), "MPI_Comm_size");
  MPI_Comm host = MPI_COMM_NULL;
  check(MPI_Comm_split_type(communicator_, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &host),
        "MPI_Comm_split_type");
  check(MPI_Comm_rank(host, &host_rank_), "MPI_Comm_rank");
  check(MPI_Comm_free(&host), "MPI_Comm_free");
  decomposition_ = SlabDecomposition(grid, SlabDecomposition::longest_axis(grid), rank_count_);
}

std::vector<std::uint64_t> MpiRankExchange::local_layer_costs(
    const ParticleState& state, const std::vector<std::uint8_t>& counted) const {
  std::vector<std::uint64_t> counts(decomposition_.layer_count(), 0);
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!counted.empty() && counted[i] == 0) continue;
    counts[decomposition_.layer_of(decomposition_.coordinate(state.position[i]))] +=
        cost_of(state.kind[i]);
  }
  return counts;
}

std::vector<std::uint64_t> MpiRankExchange::layer_costs(
    const ParticleState& state, const std::vector<std::uint8_t>& counted) const {
  std::vector<std::uint64_t> counts = local_layer_costs(state, counted);
  check(MPI_Allreduce(MPI_IN_PLACE, counts.data(), static_cast<int>(counts.size()), MPI_UINT64_T,
                      MPI_SUM, communicator_),
        "MPI_Allreduce");
  return counts;
}

ParticleState MpiRankExchange::select_part(const ParticleState& all) {
  // Every rank holds `all`: the local costs (no communication needed) are the same everywhere.
  decomposition_.balance(local_layer_costs(all, {}));
  ParticleState part;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (decomposition_.owner_of(decomposition_.coordinate(all.position[i])) == rank_)
      append(part, pack(all, i), !all.previous_velocity.empty());
  }
  steps_since_rebalance_ = 0;
  return part;
}

std::string MpiRankExchange::describe() {
  double counts[3] = {static_cast<double>(migrants_received_),
                      static_cast<double>(body_migrants_received_),
                      static_cast<double>(halo_received_)};
  sum(counts, 3);
  const double exchanges = static_cast<double>(exchanges_);  // the same on every rank
  double slowest = exchange_seconds_;
  maximum(&slowest, 1);
  std::ostringstream text;
  text << rank_count_ << " ranks, slabs along "
       << "xyz"[decomposition_.axis()] << " cut at ";
  for (int r = 1; r < rank_count_; ++r)
    text << (r > 1 ? ", " : "") << decomposition_.lower_bound(r);
  text << " m; " << rebalance_count_ << " rebalances; " << static_cast<std::uint64_t>(counts[0])
       << " particles changed rank (" << static_cast<std::uint64_t>(counts[1])
       << " body particles); halo "
       << static_cast<std::uint64_t>(exchanges > 0 ? counts[2] / (exchanges * rank_count_) : 0.0)
       << " particles per rank and step; exchanges " << std::setprecision(3) << slowest
       << " s on the slowest rank";
  return text.str();
}

void MpiRankExchange::rebalance_if_uneven(const ParticleState& state,
                                          const std::vector<std::uint8_t>& owned) {
  ++steps_since_rebalance_;
  if (steps_since_rebalance_ < static_cast<std::uint64_t>(kRebalanceInterval)) return;
  std::uint64_t cost = 0;
  for (std::size_t i = 0; i < state.size(); ++i) cost += owned[i] ? cost_of(state.kind[i]) : 0;
  double counts[2] = {static_cast<double>(cost), 0.0};
  counts[1] = counts[0];
  check(MPI_Allreduce(MPI_IN_PLACE, &counts[0], 1, MPI_DOUBLE, MPI_MAX, communicator_),
        "MPI_Allreduce");
  check(MPI_Allreduce(MPI_IN_PLACE, &counts[1], 1, MPI_DOUBLE, MPI_SUM, communicator_),
        "MPI_Allreduce");
  const double mean = counts[1] / rank_count_;
  steps_since_rebalance_ = 0;
  if (mean <= 0.0 || counts[0] <= kImbalanceTolerance * mean) return;
  // Cut again where that takes a twentieth off the costliest part (whole layers may allow less).
  const std::vector<std::uint64_t> costs = layer_costs(state, owned);
  SlabDecomposition candidate = decomposition_;
  candidate.balance(costs);
  if (static_cast<double>(candidate.largest_part(costs)) >
      0.95 * static_cast<double>(decomposition_.largest_part(costs)))
    return;
  decomposition_ = candidate;
  ++rebalance_count_;
}

void MpiRankExchange::exchange(ParticleState& state, std::vector<std::uint8_t>& halo,
                               const std::vector<std::uint8_t>& drop, MemberSprings springs) {
  const double start = MPI_Wtime();
  const bool verlet = !state.previous_velocity.empty();
  // 1. This rank's particles: not last step's halo, not flagged.
  std::vector<std::uint8_t> owned(state.size());
  for (std::size_t i = 0; i < state.size(); ++i) owned[i] = halo[i] == 0 && drop[i] == 0;
  rebalance_if_uneven(state, owned);

  // 2. Migrants to their owners, with their springs.
  std::vector<std::vector<PackedParticle>> migrants(rank_count_);
  std::vector<std::vector<PackedSprings>> migrant_springs(rank_count_);
  ParticleState kept;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!owned[i]) continue;
    const int owner = decomposition_.owner_of(decomposition_.coordinate(state.position[i]));
    if (owner == rank_) {
      append(kept, pack(state, i), verlet);
      continue;
    }
    migrants[owner].push_back(pack(state, i));
    const std::uint32_t member = state.id[i] - springs.first_member_id;
    if (springs.records && particle_type(state.kind[i]) == ParticleType::body &&
        member < springs.member_count) {
      PackedSprings packed{member, {}};
      std::memcpy(packed.records, springs.records + std::size_t{member} * kContactCapacity,
                  sizeof(packed.records));
      migrant_springs[owner].push_back(packed);
    }
  }
  for (const PackedParticle& p : all_to_all(communicator_, migrants)) {
    append(kept, p, verlet);
    ++migrants_received_;
    if (particle_type(p.kind) == ParticleType::body) ++body_migrants_received_;
  }
  for (const PackedSprings& packed : all_to_all(communicator_, migrant_springs)) {
    std::memcpy(springs.records + std::size_t{packed.member} * kContactCapacity, packed.records,
                sizeof(packed.records));
  }

  // 3. The halo: copies of this rank's particles near its slab's boundaries for every rank whose
  // slab they are within halo_width_ of.
  std::vector<std::vector<PackedParticle>> copies(rank_count_);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const double x = decomposition_.coordinate(kept.position[i]);
    if (!decomposition_.near_boundary(rank_, x, halo_width_)) continue;
    for (int r = 0; r < rank_count_; ++r) {
      if (r != rank_ && decomposition_.within(r, x, halo_width_))
        copies[r].push_back(pack(kept, i));
    }
  }
  const std::size_t owned_count = kept.size();
  const std::vector<PackedParticle> halo_copies = all_to_all(communicator_, copies);
  for (const PackedParticle& p : halo_copies) append(kept, p, verlet);
  halo_received_ += halo_copies.size();
  ++exchanges_;
  halo.assign(kept.size(), 1);
  std::fill(halo.begin(), halo.begin() + static_cast<std::ptrdiff_t>(owned_count), std::uint8_t{0});
  state = std::move(kept);
  exchange_seconds_ += MPI_Wtime() - start;
}

ExchangeInterior MpiRankExchange::interior() const {
  // The complement of SlabDecomposition::near_boundary within this rank's slab.
  const bool periodic = decomposition_.periodic();
  const double unbounded = std::numeric_limits<double>::max();
  ExchangeInterior interior;
  interior.axis = decomposition_.axis();
  interior.lower =
      rank_ > 0 || periodic ? decomposition_.lower_bound(rank_) + halo_width_ : -unbounded;
  interior.upper = rank_ < rank_count_ - 1 || periodic
                       ? decomposition_.upper_bound(rank_) - halo_width_
                       : unbounded;
  interior.everything =
      steps_since_rebalance_ + 1 >= static_cast<std::uint64_t>(kRebalanceInterval);
  return interior;
}

void MpiRankExchange::sum(double* values, std::size_t count) {
  // Reduced on rank 0 in one order and sent from there: the same bits everywhere.
  const int n = static_cast<int>(count);
  if (rank_ == 0) {
    check(MPI_Reduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM, 0, communicator_), "MPI_Reduce");
  } else {
    check(MPI_Reduce(values, nullptr, n, MPI_DOUBLE, MPI_SUM, 0, communicator_), "MPI_Reduce");
  }
  check(MPI_Bcast(values, n, MPI_DOUBLE, 0, communicator_), "MPI_Bcast");
}

void MpiRankExchange::maximum(double* values, std::size_t count) {
  check(MPI_Allreduce(MPI_IN_PLACE, values, static_cast<int>(count), MPI_DOUBLE, MPI_MAX,
                      communicator_),
        "MPI_Allreduce");
}

void MpiRankExchange::minimum(double* values, std::size_t count) {
  check(MPI_Allreduce(MPI_IN_PLACE, values, static_cast<int>(count), MPI_DOUBLE, MPI_MIN,
                      communicator_),
        "MPI_Allreduce");
}

void MpiRankExchange::combine_report(StepReport& report) {
  static_assert(std::is_trivially_copyable_v<LostParticle>);
  report.lost = gather_on_all(communicator_, rank_count_, report.lost);
  std::uint64_t overflow = report.contact_overflow;
  check(MPI_Allreduce(MPI_IN_PLACE, &overflow, 1, MPI_UINT64_T, MPI_SUM, communicator_),
        "MPI_Allreduce");
  report.contact_overflow = overflow;
  // The lowest rank with a non-finite particle tells the others which one.
  int first = report.non_finite ? rank_ : rank_count_;
  check(MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, communicator_), "MPI_Allreduce");
  if (first == rank_count_) return;
  struct {
    std::uint32_t id;
    Vector3d position;
    std::uint32_t text_length;
  } header{report.non_finite_id, report.non_finite_position,
           static_cast<std::uint32_t>(report.non_finite_what.size())};
  check(MPI_Bcast(&header, sizeof(header), MPI_BYTE, first, communicator_), "MPI_Bcast");
  std::string what(header.text_length, ' ');
  if (rank_ == first) what = report.non_finite_what;
  check(MPI_Bcast(what.data(), static_cast<int>(what.size()), MPI_CHAR, first, communicator_),
        "MPI_Bcast");
  report.non_finite = true;
  report.non_finite_id = header.id;
  report.non_finite_position = header.position;
  report.non_finite_what = what;
}

void MpiRankExchange::gather_particles(ParticleState& state) {
  std::vector<PackedParticle> local(state.size());
  for (std::size_t i = 0; i < state.size(); ++i) local[i] = pack(state, i);
  const bool verlet = !state.previous_velocity.empty();
  const std::vector<PackedParticle> all = gather_on_root(communicator_, rank_count_, local);
  ParticleState gathered;
  for (const PackedParticle& p : all) append(gathered, p, verlet);
  state = std::move(gathered);
}

void MpiRankExchange::gather_springs(std::vector<ContactRecord>& records,
                                     const std::vector<std::uint8_t>& owned) {
  std::vector<PackedSprings> local;
  for (std::size_t m = 0; m < owned.size(); ++m) {
    if (!owned[m]) continue;
    PackedSprings packed{static_cast<std::uint32_t>(m), {}};
    std::memcpy(packed.records, records.data() + m * kContactCapacity, sizeof(packed.records));
    local.push_back(packed);
  }
  for (const PackedSprings& packed : gather_on_root(communicator_, rank_count_, local)) {
    std::memcpy(records.data() + std::size_t{packed.member} * kContactCapacity, packed.records,
                sizeof(packed.records));
  }
}

}  // namespace scree::distributed
