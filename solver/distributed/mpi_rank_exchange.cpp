#include "solver/distributed/mpi_rank_exchange.hpp"

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <limits>
#include <memory>
#include <numeric>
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

// A message block to one rank: kMessageParts counts (migrants, halo copies, springs), then the
// records in that order.
constexpr int kMessageParts = 3;

std::size_t message_bytes(const std::uint64_t* counts) {
  return (counts[0] + counts[1]) * sizeof(PackedParticle) + counts[2] * sizeof(PackedSprings);
}

template <class T>
unsigned char* copy_out(unsigned char* block, const std::vector<T>& records) {
  if (records.empty()) return block;
  std::memcpy(block, records.data(), records.size() * sizeof(T));
  return block + records.size() * sizeof(T);
}

// What a particle weighs in the balance: a fluid particle walks its neighbours in every pass; most
// wall particles have no fluid near and skip the walk.
std::uint64_t cost_of(std::uint32_t kind) {
  return is_fluid(kind) ? MpiRankExchange::kFluidCost : 1;
}

}  // namespace

// An exchange between begin_exchange and finish_exchange: what stays, the blocks sent and
// received, and the two requests (counts, then blocks).
struct MpiRankExchange::PendingExchange {
  bool verlet = false;
  MemberSprings springs;
  ParticleState kept;                      // this rank's particles that stay
  std::vector<PackedParticle> own_copies;  // migrants sent off that stay here as halo
  std::vector<std::uint64_t> send_counts, receive_counts;
  std::vector<int> send_bytes, send_offsets, receive_bytes, receive_offsets;
  std::vector<unsigned char> send, receive;
  MPI_Request counts_request = MPI_REQUEST_NULL;
  MPI_Request blocks_request = MPI_REQUEST_NULL;
  bool blocks_posted = false;
  bool whole = false;  // begun and finished by exchange(), with nothing in between
};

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

MpiRankExchange::~MpiRankExchange() = default;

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

ParticleState MpiRankExchange::select_share(const ParticleState& share) {
  decomposition_.balance(layer_costs(share, {}));  // the costs of all shares
  // A rank with an empty share cannot tell whether the run keeps the Verlet fields: ask all.
  double verlet = share.previous_velocity.empty() ? 0.0 : 1.0;
  maximum(&verlet, 1);
  // One exchange sends every particle to its owner (the halo it also builds is left out; the
  // first step's exchange makes it); the run's traffic counts start after it. begin_exchange
  // copies what it keeps and sends, so the share is not copied first.
  const std::uint64_t counts[4] = {migrants_received_, body_migrants_received_, halo_received_,
                                   exchanges_};
  const double seconds = exchange_seconds_;
  std::vector<std::uint8_t> halo(share.size(), 0);
  with_previous_ = verlet > 0.0;
  begin_exchange(share, halo, std::vector<std::uint8_t>(share.size(), 0), {});
  pending_->whole = true;
  ParticleState part;
  finish_exchange(part, halo);
  with_previous_ = false;
  migrants_received_ = counts[0];
  body_migrants_received_ = counts[1];
  halo_received_ = counts[2];
  exchanges_ = counts[3];
  exchange_seconds_ = seconds;
  steps_since_rebalance_ = 0;
  // In id order, as select_part leaves them (the case's order): the particles a rank starts with
  // do not depend on who read which share, so neither does the round-off of the sums over them.
  const ParticleState received = without_flagged(part, halo);
  std::vector<std::size_t> order(received.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return received.id[a] < received.id[b]; });
  ParticleState sorted;
  for (const std::size_t i : order) append(sorted, pack(received, i), verlet > 0.0);
  return sorted;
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
       << " s on the slowest rank (" << overlapped_exchanges_ << " of " << exchanges_
       << " overlapped with computation)";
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

void MpiRankExchange::begin_exchange(const ParticleState& state,
                                     const std::vector<std::uint8_t>& halo,
                                     const std::vector<std::uint8_t>& drop, MemberSprings springs) {
  if (pending_) throw std::logic_error("begin_exchange: the last exchange was not finished");
  const double start = MPI_Wtime();
  pending_ = std::make_unique<PendingExchange>();
  PendingExchange& pending = *pending_;
  pending.verlet = with_previous_ || !state.previous_velocity.empty();
  pending.springs = springs;
  // 1. This rank's particles: not last step's halo, not flagged.
  std::vector<std::uint8_t> owned(state.size());
  for (std::size_t i = 0; i < state.size(); ++i) owned[i] = halo[i] == 0 && drop[i] == 0;
  rebalance_if_uneven(state, owned);

  // 2. Every particle's new owner and the ranks whose halo it falls in, from the (new) cuts that
  // every rank knows: one round of messages carries the migrants, their springs and the halo
  // copies, a migrant's included (its sender sends them, also to itself when its old slab keeps
  // it as halo).
  std::vector<std::vector<PackedParticle>> migrants(rank_count_), copies(rank_count_);
  std::vector<std::vector<PackedSprings>> migrant_springs(rank_count_);
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!owned[i]) continue;
    const double x = decomposition_.coordinate(state.position[i]);
    const int owner = decomposition_.owner_of(x);
    const PackedParticle packed = pack(state, i);
    if (owner == rank_) {
      append(pending.kept, packed, pending.verlet);
    } else {
      migrants[owner].push_back(packed);
      const std::uint32_t member = state.id[i] - springs.first_member_id;
      if (springs.records && particle_type(state.kind[i]) == ParticleType::body &&
          member < springs.member_count) {
        PackedSprings packed_springs{member, {}};
        std::memcpy(packed_springs.records,
                    springs.records + std::size_t{member} * kContactCapacity,
                    sizeof(packed_springs.records));
        migrant_springs[owner].push_back(packed_springs);
      }
    }
    if (!decomposition_.near_boundary(owner, x, halo_width_)) continue;
    for (int r = 0; r < rank_count_; ++r) {
      if (r == owner || !decomposition_.within(r, x, halo_width_)) continue;
      if (r == rank_) {
        pending.own_copies.push_back(packed);
      } else {
        copies[r].push_back(packed);
      }
    }
  }

  // 3. One block per destination: its three counts, then the migrants, the halo copies and the
  // springs. The counts go first (MPI_Ialltoall); the blocks follow once they are known.
  pending.send_counts.assign(static_cast<std::size_t>(rank_count_) * kMessageParts, 0);
  pending.send_bytes.assign(rank_count_, 0);
  for (int r = 0; r < rank_count_; ++r) {
    std::uint64_t* counts = pending.send_counts.data() + std::size_t(r) * kMessageParts;
    counts[0] = migrants[r].size();
    counts[1] = copies[r].size();
    counts[2] = migrant_springs[r].size();
    pending.send_bytes[r] = to_int(message_bytes(counts));
  }
  const std::size_t total_send = offsets_of(pending.send_bytes, pending.send_offsets);
  pending.send.resize(total_send);
  for (int r = 0; r < rank_count_; ++r) {
    unsigned char* block = pending.send.data() + pending.send_offsets[r];
    block = copy_out(block, migrants[r]);
    block = copy_out(block, copies[r]);
    copy_out(block, migrant_springs[r]);
  }
  pending.receive_counts.assign(pending.send_counts.size(), 0);
  check(MPI_Ialltoall(pending.send_counts.data(), kMessageParts, MPI_UINT64_T,
                      pending.receive_counts.data(), kMessageParts, MPI_UINT64_T, communicator_,
                      &pending.counts_request),
        "MPI_Ialltoall");
  exchange_seconds_ += MPI_Wtime() - start;
}

void MpiRankExchange::post_blocks() {
  PendingExchange& pending = *pending_;
  pending.receive_bytes.assign(rank_count_, 0);
  for (int r = 0; r < rank_count_; ++r)
    pending.receive_bytes[r] =
        to_int(message_bytes(pending.receive_counts.data() + std::size_t(r) * kMessageParts));
  const std::size_t total_receive = offsets_of(pending.receive_bytes, pending.receive_offsets);
  pending.receive.resize(total_receive);
  check(MPI_Ialltoallv(pending.send.data(), pending.send_bytes.data(), pending.send_offsets.data(),
                       MPI_BYTE, pending.receive.data(), pending.receive_bytes.data(),
                       pending.receive_offsets.data(), MPI_BYTE, communicator_,
                       &pending.blocks_request),
        "MPI_Ialltoallv");
  pending.blocks_posted = true;
}

void MpiRankExchange::progress_exchange() {
  if (!pending_) return;
  const double start = MPI_Wtime();
  PendingExchange& pending = *pending_;
  int done = 0;
  if (!pending.blocks_posted) {
    check(MPI_Test(&pending.counts_request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) post_blocks();
  } else {
    check(MPI_Test(&pending.blocks_request, &done, MPI_STATUS_IGNORE), "MPI_Test");
  }
  exchange_seconds_ += MPI_Wtime() - start;
}

void MpiRankExchange::finish_exchange(ParticleState& state, std::vector<std::uint8_t>& halo) {
  if (!pending_) throw std::logic_error("finish_exchange: no exchange was begun");
  const double start = MPI_Wtime();
  PendingExchange& pending = *pending_;
  if (!pending.blocks_posted) {
    check(MPI_Wait(&pending.counts_request, MPI_STATUS_IGNORE), "MPI_Wait");
    post_blocks();
  }
  check(MPI_Wait(&pending.blocks_request, MPI_STATUS_IGNORE), "MPI_Wait");
  // What stays, the migrants received (in rank order), then the halo: this rank's own copies
  // and those received.
  ParticleState kept = std::move(pending.kept);
  std::vector<PackedParticle> received_copies = std::move(pending.own_copies);
  for (int r = 0; r < rank_count_; ++r) {
    const std::uint64_t* counts = pending.receive_counts.data() + std::size_t(r) * kMessageParts;
    const unsigned char* block = pending.receive.data() + pending.receive_offsets[r];
    for (std::uint64_t k = 0; k < counts[0]; ++k, block += sizeof(PackedParticle)) {
      PackedParticle p;
      std::memcpy(&p, block, sizeof(p));
      append(kept, p, pending.verlet);
      ++migrants_received_;
      if (particle_type(p.kind) == ParticleType::body) ++body_migrants_received_;
    }
    for (std::uint64_t k = 0; k < counts[1]; ++k, block += sizeof(PackedParticle)) {
      PackedParticle p;
      std::memcpy(&p, block, sizeof(p));
      received_copies.push_back(p);
    }
    for (std::uint64_t k = 0; k < counts[2]; ++k, block += sizeof(PackedSprings)) {
      PackedSprings packed;
      std::memcpy(&packed, block, sizeof(packed));
      std::memcpy(pending.springs.records + std::size_t{packed.member} * kContactCapacity,
                  packed.records, sizeof(packed.records));
    }
  }
  const std::size_t owned_count = kept.size();
  for (const PackedParticle& p : received_copies) append(kept, p, pending.verlet);
  halo_received_ += received_copies.size();
  ++exchanges_;
  if (!pending.whole) ++overlapped_exchanges_;
  halo.assign(kept.size(), 1);
  std::fill(halo.begin(), halo.begin() + static_cast<std::ptrdiff_t>(owned_count), std::uint8_t{0});
  state = std::move(kept);
  pending_.reset();
  exchange_seconds_ += MPI_Wtime() - start;
}

void MpiRankExchange::exchange(ParticleState& state, std::vector<std::uint8_t>& halo,
                               const std::vector<std::uint8_t>& drop, MemberSprings springs) {
  begin_exchange(state, halo, drop, springs);
  pending_->whole = true;
  finish_exchange(state, halo);
}

bool MpiRankExchange::near_part(const Vector3d& position, double width) const {
  return decomposition_.within(rank_, decomposition_.coordinate(position), width);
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
  // Reduced on rank 0 in one order and sent from there: the same bits everywhere. In pieces
  // that an int counts (MPI's count argument).
  constexpr std::size_t kPiece = std::size_t{1} << 27;
  for (std::size_t begin = 0; begin < count; begin += kPiece) {
    double* piece = values + begin;
    const int n = static_cast<int>(count - begin < kPiece ? count - begin : kPiece);
    if (rank_ == 0) {
      check(MPI_Reduce(MPI_IN_PLACE, piece, n, MPI_DOUBLE, MPI_SUM, 0, communicator_),
            "MPI_Reduce");
    } else {
      check(MPI_Reduce(piece, nullptr, n, MPI_DOUBLE, MPI_SUM, 0, communicator_), "MPI_Reduce");
    }
    check(MPI_Bcast(piece, n, MPI_DOUBLE, 0, communicator_), "MPI_Bcast");
  }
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
