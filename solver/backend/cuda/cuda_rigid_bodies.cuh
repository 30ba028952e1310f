// The rigid bodies of the CUDA backend: the device copy of the BodySystem (body states, inertia,
// materials, mass per contact, pair table, wall normals, member offsets, contact springs in and
// out), the member -> slot map, the per-member forces, and the launches of body_kernels.cuh in
// the order OpenmpRigidBodies and OpenmpBackend::step_symplectic take them. On several ranks
// (rank_exchange.hpp) it also keeps which members this rank owns, adds the per-body sums of every
// rank between the sum and finish kernels, and hands the springs of the body particles that
// change rank to the exchange and back. Included by cuda_backend.cu only.
#pragma once

#include <cuda_runtime.h>

#include <algorithm>
#include <cstdio>
#include <cub/device/device_scan.cuh>
#include <string>
#include <utility>
#include <vector>

#include "solver/backend/cuda/body_kernels.cuh"
#include "solver/backend/cuda/cuda_backend.hpp"
#include "solver/backend/cuda/device_buffer.hpp"
#include "solver/backend/rank_exchange.hpp"
#include "solver/bodies/body_system.hpp"

namespace scree::cuda {

// Contact candidates allocated per body particle at first; the arrays grow when a step needs more.
inline constexpr std::size_t kInitialCandidatesPerMember = 16;
inline constexpr std::size_t kBytesPerCandidate = sizeof(std::uint32_t) + sizeof(std::uint8_t);

// Device bytes per body particle and per body (what CudaRigidBodies allocates at first).
inline constexpr std::size_t kBytesPerMember =
    sizeof(Vector3f) /* offset */ + sizeof(std::uint32_t) /* slot */ +
    2 * sizeof(Vector3f) /* fluid, contact force */ + 2 * sizeof(float) /* weights */ +
    2 * kContactCapacity * sizeof(ContactRecord) /* springs in, out */ +
    2 * sizeof(std::uint32_t) /* candidate counts, row starts */ +
    sizeof(Vector3d) /* position at the gathering */ +
    kInitialCandidatesPerMember * kBytesPerCandidate;
inline constexpr std::size_t kBytesPerBody =
    4 * sizeof(RigidBodyState) /* start, half, end, sub-step */ + sizeof(RigidBodyInertia) +
    2 * sizeof(BodyLoad) + 5 * sizeof(float) + 2 * sizeof(std::uint32_t) +
    kLoadSums * sizeof(double) /* per-body sums */;

class CudaRigidBodies {
 public:
  // Several ranks, before load(): the per-body sums are combined over the ranks from then on.
  void join_ranks(RankExchange& exchange) { exchange_ = &exchange; }

  // Uploads the system (only moving bodies need the device; fixed ones are walls). `period`:
  // the domain's extent per axis (the periodic images of the contact candidates).
  void load(const bodies::BodySystem& system, const Vector3d& period) {
    release();
    system_ = system;
    period_ = period;
    moving_ = system_.body_count() > 0 && system_.algorithm != bodies::RigidAlgorithm::fixed;
    if (!moving_) return;
    const std::size_t members = system_.member_count();
    const std::size_t body_count = system_.body_count();
    check_memory(members, body_count);
    try {
      offsets_.allocate(members, &bytes_);
      slots_.allocate(members, &bytes_);
      fluid_force_.allocate(members, &bytes_);
      contact_force_.allocate(members, &bytes_);
      member_weight_.allocate(members, &bytes_);
      member_near_.allocate(members, &bytes_);
      history_in_.allocate(members * kContactCapacity, &bytes_);
      history_out_.allocate(members * kContactCapacity, &bytes_);
      candidate_counts_.allocate(members + 1, &bytes_);
      candidate_begin_.allocate(members + 1, &bytes_);
      candidate_built_at_.allocate(members, &bytes_);
      candidate_valid_.allocate(1, &bytes_);
      allocate_candidates(members * kInitialCandidatesPerMember);
      std::size_t scan_bytes = 0;
      SCREE_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(nullptr, scan_bytes, candidate_counts_.data(),
                                                     candidate_begin_.data(), members + 1));
      candidate_scan_scratch_.allocate(std::max<std::size_t>(scan_bytes, 1), &bytes_);
      for (auto* states : {&start_, &half_, &end_, &substep_})
        states->allocate(body_count, &bytes_);
      inertia_.allocate(body_count, &bytes_);
      fluid_load_.allocate(body_count, &bytes_);
      contact_load_.allocate(body_count, &bytes_);
      body_weight_.allocate(body_count, &bytes_);
      mass_per_contact_.allocate(body_count, &bytes_);
      body_near_.allocate(body_count, &bytes_);
      time_step_mass_.allocate(body_count, &bytes_);
      material_.allocate(body_count, &bytes_);
      member_begin_.allocate(body_count + 1, &bytes_);
      sums_.allocate(kLoadSums * body_count, &bytes_);
      if (exchange_) owned_.allocate(members, &bytes_);
      pairs_.allocate(system_.pairs.size(), &bytes_);
      wall_normals_.allocate(system_.wall_normals.size(), &bytes_);
    } catch (const std::runtime_error& error) {
      release();
      throw CudaOutOfMemoryError(std::string("GPU memory for the rigid bodies: ") + error.what() +
                                     "; run fewer bodies or coarsen dp",
                                 0);
    }
    upload(offsets_, system_.member_offsets);
    upload(history_in_, system_.contacts);
    upload(history_out_, system_.contacts);
    upload(start_, system_.states);
    upload(inertia_, system_.inertia);
    upload(body_weight_, system_.contact_weight);
    upload(mass_per_contact_, system_.mass_per_contact);
    upload(body_near_, system_.near_weight);
    upload(time_step_mass_, system_.time_step_mass);
    upload(material_, system_.material);
    upload(member_begin_, system_.member_begin);
    upload(pairs_, system_.pairs);
    upload(wall_normals_, system_.wall_normals);
    // The DEM load of the last evaluation starts the predictor; without contacts it is zero.
    std::vector<BodyLoad> contact(body_count);
    if (contacts()) {
      for (std::size_t b = 0; b < body_count; ++b)
        contact[b] = {system_.dem_force[b], system_.dem_torque[b]};
    }
    upload(contact_load_, contact);
    SCREE_CUDA_CHECK(cudaMemset(fluid_force_.data(), 0, fluid_force_.bytes()));
    SCREE_CUDA_CHECK(cudaMemset(contact_force_.data(), 0, contact_force_.bytes()));
    SCREE_CUDA_CHECK(cudaMemset(member_weight_.data(), 0, member_weight_.bytes()));
    SCREE_CUDA_CHECK(cudaMemset(member_near_.data(), 0, member_near_.bytes()));
    SCREE_CUDA_CHECK(cudaMemset(slots_.data(), 0xff, slots_.bytes()));
    SCREE_CUDA_CHECK(cudaMemset(candidate_valid_.data(), 0, candidate_valid_.bytes()));
    SCREE_CUDA_CHECK(cudaMemset(sums_.data(), 0, sums_.bytes()));
    if (exchange_) SCREE_CUDA_CHECK(cudaMemset(owned_.data(), 0, owned_.bytes()));
  }

  // The state, DEM loads and springs back into `system` (OpenmpBackend::store_bodies).
  void store(bodies::BodySystem& system) const {
    if (system_.body_count() == 0) return;
    system = system_;
    if (!moving_) return;
    download(system.states, start_);
    if (contacts()) {
      std::vector<BodyLoad> contact(system.body_count());
      download(contact, contact_load_);
      for (std::size_t b = 0; b < contact.size(); ++b) {
        system.dem_force[b] = contact[b].force;
        system.dem_torque[b] = contact[b].torque;
      }
      download(system.contact_weight, body_weight_);
      download(system.mass_per_contact, mass_per_contact_);
      download(system.near_weight, body_near_);
      download(system.time_step_mass, time_step_mass_);
      download(system.contacts, history_in_);
    }
  }

  bool moving() const { return moving_; }
  bool contacts() const { return moving_ && system_.algorithm == bodies::RigidAlgorithm::dem; }
  int substeps_max() const { return system_.substeps_max; }
  // The stream of the sub-step launches (count_pass, launch_member_pass, sum_loads, half_state,
  // full_step, place): the legacy default stream (null), or the capture stream of the DEM
  // sub-step graph (substep_graph.cuh) while it records them.
  void launch_on(cudaStream_t stream) { stream_ = stream; }
  std::size_t allocated_bytes() const { return bytes_; }
  std::uint32_t member_count() const { return static_cast<std::uint32_t>(system_.member_count()); }
  std::uint32_t body_count() const { return static_cast<std::uint32_t>(system_.body_count()); }

  // After each sort (the candidates, which name slots, are gathered again by the start pass);
  // `halo` (several ranks) tells the members this rank owns.
  void index_members(const std::uint32_t* kinds, const std::uint32_t* ids, std::uint32_t count,
                     const std::uint8_t* halo) {
    SCREE_CUDA_CHECK(cudaMemsetAsync(slots_.data(), 0xff, slots_.bytes()));
    if (exchange_) SCREE_CUDA_CHECK(cudaMemsetAsync(owned_.data(), 0, owned_.bytes()));
    if (contacts())
      SCREE_CUDA_CHECK(cudaMemsetAsync(candidate_valid_.data(), 0, sizeof(std::uint32_t)));
    if (count == 0) return;
    member_slots_kernel<<<block_count(count), kBlockSize>>>(kinds, ids, count,
                                                            system_.first_member_id, member_count(),
                                                            slots_.data(), halo, owned_.data());
    SCREE_CUDA_CHECK_LAUNCH("member_slots_kernel");
  }

  // Several ranks, before an exchange: the springs of this rank's members among `leaving` (the
  // particles handed to it, some of which change rank) copied to the host; the exchange reads
  // them there and writes those of the members it brings in. Without contacts there are none.
  MemberSprings springs_for_exchange(const ParticleState& leaving) {
    if (!contacts()) return {};
    host_springs_.resize(system_.contacts.size());
    listed_members(leaving, {});
    move_springs(true);
    return {host_springs_.data(), system_.first_member_id, member_count()};
  }

  // After it: the springs of the members this rank owns among `arrived` (halo[k] == kOwned; the
  // migrants received and the leaving ones that stayed) onto the device.
  void springs_after_exchange(const ParticleState& arrived, const std::vector<std::uint8_t>& halo) {
    if (!contacts()) return;
    listed_members(arrived, halo);
    move_springs(false);
  }

  // 1 for the members this rank owns (every rank's together: each member once); none on one rank
  // or without contacts (no springs to gather).
  std::vector<std::uint8_t> owned_members() const {
    std::vector<std::uint8_t> owned;
    if (exchange_ && contacts()) download(owned, owned_);
    return owned;
  }

  BodyCoupling coupling(float body_particle_mass) {
    return {fluid_force_.data(), system_.first_member_id, member_count(), body_particle_mass};
  }

  // The first half of every contact evaluation (OpenmpRigidBodies::count_pass): the contact
  // weights of every member at `view`, then per body, and the masses per contact from them.
  void count_pass(const DeviceParticleView& view, const CellNeighbourWalker& walker) {
    if (member_count() == 0) return;
    contact_count_kernel<<<block_count(member_count()), kBlockSize, 0, stream_>>>(
        view, walker, dem_model(), member_arrays(), candidate_arrays());
    SCREE_CUDA_CHECK_LAUNCH("contact_count_kernel");
    const unsigned int blocks = (body_count() + kBodiesPerBlock - 1) / kBodiesPerBlock;
    body_masses_kernel<<<blocks, kBlockSize, 0, stream_>>>(member_arrays(), body_arrays(),
                                                           sums_.data());
    SCREE_CUDA_CHECK_LAUNCH("body_masses_kernel");
    combine_over_ranks(kMassSums);
    body_masses_finish_kernel<<<block_count(body_count()), kBlockSize, 0, stream_>>>(sums_.data(),
                                                                                     body_arrays());
    SCREE_CUDA_CHECK_LAUNCH("body_masses_finish_kernel");
  }

  // The contact candidates of every member at `view` (after the sort): counts, their scan, the
  // rows; the total lands in the step's counters.
  void gather_candidates(const DeviceParticleView& view, const CellNeighbourWalker& walker,
                         StepCounters* counters) {
    if (member_count() == 0) return;
    const std::uint32_t members = member_count();
    candidate_count_kernel<<<block_count(members + 1), kBlockSize>>>(
        view, walker, dem_model(), member_arrays(), candidate_counts_.data());
    SCREE_CUDA_CHECK_LAUNCH("candidate_count_kernel");
    std::size_t scan_bytes = candidate_scan_scratch_.bytes();
    SCREE_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(candidate_scan_scratch_.data(), scan_bytes,
                                                   candidate_counts_.data(),
                                                   candidate_begin_.data(), members + 1));
    candidate_fill_kernel<<<block_count(members), kBlockSize>>>(
        view, walker, dem_model(), member_arrays(), candidate_arrays(), counters);
    SCREE_CUDA_CHECK_LAUNCH("candidate_fill_kernel");
  }

  // After the start pass's counters are read: when the candidates did not fit (that pass walked
  // the cells), the arrays grow by a quarter more than needed and are gathered again at `view`
  // (the start state, still in place), so the rest of the step scans them.
  void fit_candidates(std::uint32_t total, const DeviceParticleView& view,
                      const CellNeighbourWalker& walker, StepCounters* counters) {
    if (!contacts() || total <= candidate_particles_.size()) return;
    allocate_candidates(static_cast<std::size_t>(total) + total / 4);
    gather_candidates(view, walker, counters);
  }

  // The start pass's member half: fluid forces from the rates, and (with contacts) the
  // candidates, the count pass and the DEM at the start state, springs not advanced, nothing
  // committed.
  void start_pass(const DeviceParticleView& view, const CellNeighbourWalker& walker,
                  const float4* rates, float body_particle_mass, StepCounters* counters) {
    if (contacts()) {
      gather_candidates(view, walker, counters);
      count_pass(view, walker);
    }
    launch_member_pass(view, walker, rates, body_particle_mass, contacts(), 0.0f, -1.0f, counters);
  }

  // The DEM alone (the half-step pass with one sub-step, and every sub-step), after its count
  // pass.
  void contact_pass(const DeviceParticleView& view, const CellNeighbourWalker& walker,
                    float spring_dt, float commit_dt, StepCounters* counters) {
    count_pass(view, walker);
    launch_member_pass(view, walker, nullptr, 0.0f, true, spring_dt, commit_dt, counters);
  }

  // The springs written by the last committing evaluation become the current ones.
  void commit_history() { history_in_.swap(history_out_); }

  enum class Pose { start, half, end, substep };

  void sum_loads(Pose pose, bool with_fluid, bool with_contacts) {
    if (!with_fluid && !with_contacts) return;
    const unsigned int blocks = (body_count() + kBodiesPerBlock - 1) / kBodiesPerBlock;
    body_loads_kernel<<<blocks, kBlockSize, 0, stream_>>>(
        states(pose), member_arrays(), body_arrays(), with_fluid, with_contacts, sums_.data());
    SCREE_CUDA_CHECK_LAUNCH("body_loads_kernel");
    combine_over_ranks(kLoadSums);
    body_loads_finish_kernel<<<block_count(body_count()), kBlockSize, 0, stream_>>>(
        sums_.data(), body_arrays(), with_fluid, with_contacts);
    SCREE_CUDA_CHECK_LAUNCH("body_loads_finish_kernel");
  }

  void half_state(Pose from, Pose to, const Vector3d& gravity, double dt) {
    body_half_kernel<<<block_count(body_count()), kBlockSize, 0, stream_>>>(
        states(from), body_arrays(), gravity, dt, states(to));
    SCREE_CUDA_CHECK_LAUNCH("body_half_kernel");
  }

  void full_step(Pose from, Pose half, Pose to, const Vector3d& gravity, double dt, bool wrap,
                 const ParticleLimits& limits) {
    body_full_kernel<<<block_count(body_count()), kBlockSize, 0, stream_>>>(
        states(from), states(half), body_arrays(), gravity, dt, wrap, limits, states(to));
    SCREE_CUDA_CHECK_LAUNCH("body_full_kernel");
  }

  void place(Pose pose, const std::uint32_t* kinds, const ParticleLimits& limits, bool check,
             Vector3d* positions, float4* velocity_density, std::uint8_t* flags,
             StepCounters* counters) {
    if (member_count() == 0) return;
    place_members_kernel<<<block_count(member_count()), kBlockSize, 0, stream_>>>(
        states(pose), member_arrays(), candidate_arrays(), system_.dem_model().contact_distance,
        kinds, limits, check, positions, velocity_density, flags, counters);
    SCREE_CUDA_CHECK_LAUNCH("place_members_kernel");
  }

  // The end state becomes the next step's start.
  void finish_step() { start_.swap(end_); }

  void copy_states(Pose from, Pose to) {
    SCREE_CUDA_CHECK(
        cudaMemcpyAsync(states(to), states(from), start_.bytes(), cudaMemcpyDeviceToDevice));
  }

 private:
  template <class T>
  static void upload(DeviceBuffer<T>& device, const std::vector<T>& host) {
    if (host.empty()) return;
    SCREE_CUDA_CHECK(
        cudaMemcpy(device.data(), host.data(), host.size() * sizeof(T), cudaMemcpyHostToDevice));
  }
  template <class T>
  static void download(std::vector<T>& host, const DeviceBuffer<T>& device) {
    host.resize(device.size());
    if (host.empty()) return;
    SCREE_CUDA_CHECK(
        cudaMemcpy(host.data(), device.data(), host.size() * sizeof(T), cudaMemcpyDeviceToHost));
  }

  // Several ranks: the first `per_body` sums of every body added over the ranks (the same bits on
  // each), through the host.
  void combine_over_ranks(int per_body) {
    if (!exchange_) return;
    const std::size_t count = static_cast<std::size_t>(per_body) * body_count();
    host_sums_.resize(count);
    SCREE_CUDA_CHECK(cudaMemcpy(host_sums_.data(), sums_.data(), count * sizeof(double),
                                cudaMemcpyDeviceToHost));
    exchange_->sum(host_sums_.data(), count);
    SCREE_CUDA_CHECK(cudaMemcpy(sums_.data(), host_sums_.data(), count * sizeof(double),
                                cudaMemcpyHostToDevice));
  }

  // The member indices of the body particles of `state` (those with halo[k] == kOwned when `halo`
  // is not empty), onto the device for move_springs.
  void listed_members(const ParticleState& state, const std::vector<std::uint8_t>& halo) {
    listed_.clear();
    for (std::size_t k = 0; k < state.size(); ++k) {
      if (particle_type(state.kind[k]) != ParticleType::body) continue;
      if (!halo.empty() && halo[k] != kOwned) continue;
      const std::uint32_t member = state.id[k] - system_.first_member_id;
      if (member < member_count()) listed_.push_back(member);
    }
    if (listed_.size() > listed_members_.size()) {
      listed_members_.allocate(listed_.size() + listed_.size() / 4, &bytes_);
      listed_springs_.allocate(listed_members_.size() * kContactCapacity, &bytes_);
    }
    if (!listed_.empty()) {
      SCREE_CUDA_CHECK(cudaMemcpy(listed_members_.data(), listed_.data(),
                                  listed_.size() * sizeof(std::uint32_t), cudaMemcpyHostToDevice));
    }
  }

  // The current springs of the listed members: device -> host_springs_ (`to_host`) or back.
  void move_springs(bool to_host) {
    const std::size_t count = listed_.size();
    if (count == 0) return;
    const std::size_t records = count * kContactCapacity;
    if (to_host) {
      gather_springs_kernel<<<block_count(static_cast<std::uint32_t>(records)), kBlockSize>>>(
          history_in_.data(), listed_members_.data(), count, listed_springs_.data());
      SCREE_CUDA_CHECK_LAUNCH("gather_springs_kernel");
      packed_springs_.resize(records);
      SCREE_CUDA_CHECK(cudaMemcpy(packed_springs_.data(), listed_springs_.data(),
                                  records * sizeof(ContactRecord), cudaMemcpyDeviceToHost));
      for (std::size_t k = 0; k < count; ++k) {
        std::copy_n(packed_springs_.data() + k * kContactCapacity, kContactCapacity,
                    host_springs_.data() + std::size_t{listed_[k]} * kContactCapacity);
      }
    } else {
      packed_springs_.resize(records);
      for (std::size_t k = 0; k < count; ++k) {
        std::copy_n(host_springs_.data() + std::size_t{listed_[k]} * kContactCapacity,
                    kContactCapacity, packed_springs_.data() + k * kContactCapacity);
      }
      SCREE_CUDA_CHECK(cudaMemcpy(listed_springs_.data(), packed_springs_.data(),
                                  records * sizeof(ContactRecord), cudaMemcpyHostToDevice));
      scatter_springs_kernel<<<block_count(static_cast<std::uint32_t>(records)), kBlockSize>>>(
          listed_springs_.data(), listed_members_.data(), count, history_in_.data());
      SCREE_CUDA_CHECK_LAUNCH("scatter_springs_kernel");
    }
  }

  // Free device memory, and what of it new buffers may take: the driver keeps 2 % of the card, at
  // least 256 MiB (as plan_cuda_memory does).
  struct DeviceMemory {
    std::size_t free_bytes = 0, usable_bytes = 0;
  };
  static DeviceMemory device_memory() {
    std::size_t free_bytes = 0, total_bytes = 0;
    SCREE_CUDA_CHECK(cudaMemGetInfo(&free_bytes, &total_bytes));
    const std::size_t reserve = std::max<std::size_t>(total_bytes / 50, std::size_t{256} << 20);
    return {free_bytes, free_bytes > reserve ? free_bytes - reserve : 0};
  }

  static void check_memory(std::size_t members, std::size_t body_count) {
    const std::size_t need = members * kBytesPerMember + body_count * kBytesPerBody + (1 << 20);
    const DeviceMemory memory = device_memory();
    if (need > memory.usable_bytes) {
      char text[512];
      std::snprintf(text, sizeof(text),
                    "GPU out of memory: %zu bodies with %zu body particles need %.2f GiB "
                    "(%zu bytes per body particle, %zu per body) but %.2f GiB are free; run "
                    "fewer bodies, coarsen dp or run on the CPU backend",
                    body_count, members, need / (1024.0 * 1024 * 1024), kBytesPerMember,
                    kBytesPerBody, memory.free_bytes / (1024.0 * 1024 * 1024));
      throw CudaOutOfMemoryError(text, 0);
    }
  }

  void launch_member_pass(const DeviceParticleView& view, const CellNeighbourWalker& walker,
                          const float4* rates, float body_particle_mass, bool contacts,
                          float spring_dt, float commit_dt, StepCounters* counters) {
    if (member_count() == 0) return;
    member_pass_kernel<<<block_count(member_count()), kBlockSize, 0, stream_>>>(
        view, walker, dem_model(), member_arrays(), candidate_arrays(), rates, body_particle_mass,
        contacts, history_in_.data(), history_out_.data(), spring_dt, commit_dt, counters);
    SCREE_CUDA_CHECK_LAUNCH("member_pass_kernel");
  }

  // The host model with its arrays replaced by the device copies. A new array in DemModel would
  // otherwise reach the kernels as a host pointer: the size check makes that a compile error
  // here (give the new array a device buffer, then update the size).
  static_assert(sizeof(DemModel) ==
                    4 * sizeof(std::uint32_t) + 5 * sizeof(void*) + 3 * sizeof(std::uint32_t) + 4,
                "DemModel changed: mirror its new fields on the device in CudaRigidBodies");
  DemModel dem_model() const {
    DemModel model = system_.dem_model();
    model.pairs = pairs_.data();
    model.body_material = material_.data();
    model.body_mass_per_contact = mass_per_contact_.data();
    model.body_time_step_mass = time_step_mass_.data();
    model.wall_normals = wall_normals_.data();
    return model;
  }

  MemberArrays member_arrays() const {
    return {slots_.data(),         offsets_.data(),     fluid_force_.data(), contact_force_.data(),
            member_weight_.data(), member_near_.data(), member_count(),      owned_.data()};
  }

  CandidateArrays candidate_arrays() const {
    return {candidate_begin_.data(),
            candidate_particles_.data(),
            candidate_images_.data(),
            candidate_built_at_.data(),
            candidate_valid_.data(),
            static_cast<std::uint32_t>(candidate_particles_.size()),
            period_};
  }

  // The candidate rows with room for `capacity` candidates, after a check of the free memory.
  void allocate_candidates(std::size_t capacity) {
    candidate_particles_.release();
    candidate_images_.release();
    const std::size_t need = capacity * kBytesPerCandidate;
    const DeviceMemory memory = device_memory();
    if (need > memory.usable_bytes) {
      char text[512];
      std::snprintf(text, sizeof(text),
                    "GPU out of memory: %zu DEM contact candidates of %u body particles need "
                    "%.2f GiB but %.2f GiB are free; run fewer bodies, coarsen dp or run on the "
                    "CPU backend",
                    capacity, member_count(), need / (1024.0 * 1024 * 1024),
                    memory.free_bytes / (1024.0 * 1024 * 1024));
      throw CudaOutOfMemoryError(text, 0);
    }
    candidate_particles_.allocate(capacity, &bytes_);
    candidate_images_.allocate(capacity, &bytes_);
  }

  BodyArrays body_arrays() const {
    return {member_begin_.data(), inertia_.data(),        fluid_load_.data(),
            contact_load_.data(), body_weight_.data(),    mass_per_contact_.data(),
            body_near_.data(),    time_step_mass_.data(), body_count()};
  }

  RigidBodyState* states(Pose pose) const {
    switch (pose) {
      case Pose::start:
        return start_.data();
      case Pose::half:
        return half_.data();
      case Pose::end:
        return end_.data();
      default:
        return substep_.data();
    }
  }

  void release() {
    for (auto* buffer : {&offsets_, &fluid_force_, &contact_force_}) buffer->release();
    for (auto* buffer : {&slots_, &material_, &member_begin_}) buffer->release();
    for (auto* buffer : {&member_weight_, &member_near_, &body_weight_, &mass_per_contact_})
      buffer->release();
    body_near_.release();
    time_step_mass_.release();
    history_in_.release();
    history_out_.release();
    for (auto* buffer :
         {&candidate_counts_, &candidate_begin_, &candidate_particles_, &candidate_valid_})
      buffer->release();
    candidate_images_.release();
    candidate_built_at_.release();
    candidate_scan_scratch_.release();
    for (auto* states : {&start_, &half_, &end_, &substep_}) states->release();
    inertia_.release();
    fluid_load_.release();
    contact_load_.release();
    pairs_.release();
    wall_normals_.release();
    sums_.release();
    owned_.release();
    listed_members_.release();
    listed_springs_.release();
    moving_ = false;
  }

  bodies::BodySystem system_;  // host copy: what the device does not change
  Vector3d period_{0.0, 0.0, 0.0};
  bool moving_ = false;
  std::size_t bytes_ = 0;
  DeviceBuffer<Vector3f> offsets_, fluid_force_, contact_force_;
  DeviceBuffer<std::uint32_t> slots_, material_, member_begin_;
  DeviceBuffer<float> member_weight_, member_near_, body_weight_, mass_per_contact_;
  DeviceBuffer<float> body_near_, time_step_mass_;
  DeviceBuffer<ContactRecord> history_in_, history_out_;
  DeviceBuffer<std::uint32_t> candidate_counts_, candidate_begin_, candidate_particles_;
  DeviceBuffer<std::uint32_t> candidate_valid_;
  DeviceBuffer<std::uint8_t> candidate_images_, candidate_scan_scratch_;
  DeviceBuffer<Vector3d> candidate_built_at_;
  DeviceBuffer<RigidBodyState> start_, half_, end_, substep_;
  cudaStream_t stream_ = nullptr;
  DeviceBuffer<RigidBodyInertia> inertia_;
  DeviceBuffer<BodyLoad> fluid_load_, contact_load_;
  DeviceBuffer<ContactPairParameters> pairs_;
  DeviceBuffer<Vector3f> wall_normals_;
  DeviceBuffer<double> sums_;  // kLoadSums (or kMassSums) per body
  // Several ranks.
  RankExchange* exchange_ = nullptr;
  // Per member: 1 when this rank owns it; allocated on several ranks only (data() is null on one).
  DeviceBuffer<std::uint8_t> owned_;
  std::vector<double> host_sums_;
  std::vector<ContactRecord> host_springs_;  // what the exchange reads and writes, per member
  std::vector<std::uint32_t> listed_;        // members whose springs move (listed_members)
  std::vector<ContactRecord> packed_springs_;
  DeviceBuffer<std::uint32_t> listed_members_;
  DeviceBuffer<ContactRecord> listed_springs_;
};

}  // namespace scree::cuda
