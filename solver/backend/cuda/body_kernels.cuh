// The kernels of moving rigid bodies and DCDEM contacts (CPU: openmp_rigid_bodies.{hpp,cpp} and
// OpenmpBackend::step_symplectic). Thin loop bodies around the shared HOSTDEVICE physics:
// count_dem_contacts and compute_dem_contacts (one thread per body particle), member_arm /
// rigid_member_pose / total_body_load / body_mass_per_contact (physics/bodies/body_loads.hpp),
// rigid_body_half_state and rigid_body_full_step (one thread per body), wrap_or_check_axis and
// check_particle. The per-body force and torque sums are a segmented reduction: one warp per body
// over its contiguous members [member_begin[b], member_begin[b+1]), in double, as the CPU sums
// them. On several ranks (rank_exchange.hpp) a rank evaluates and sums only the members it owns
// (those in its halo are present, placed and touched, but another rank's), and the per-body sums
// are combined over the ranks between the sum kernels and their finish kernels.
#pragma once

#include <cstdint>
#include <cub/block/block_reduce.cuh>

#include "solver/backend/cuda/step_kernels.cuh"
#include "solver/physics/bodies/body_loads.hpp"
#include "solver/physics/bodies/rigid_body_motion.hpp"
#include "solver/physics/dem/contact_candidates.hpp"
#include "solver/physics/dem/dem_contacts.hpp"

namespace scree::cuda {

inline constexpr std::uint32_t kNoSlot = 0xffffffffu;

// The device arrays of the body particles ("members", index = id - first_member_id).
struct MemberArrays {
  const std::uint32_t* __restrict__ slot = nullptr;  // particle slot after the last sort
  const Vector3f* __restrict__ offsets = nullptr;    // from the centre, reference orientation
  Vector3f* __restrict__ fluid_force = nullptr;
  Vector3f* __restrict__ contact_force = nullptr;
  float* __restrict__ contact_weight = nullptr;
  float* __restrict__ near_weight = nullptr;  // pairs within 2 dp (count_dem_contacts)
  std::uint32_t count = 0;
  // Several ranks: 1 for the members this rank owns (member_slots_kernel); null on one rank.
  const std::uint8_t* __restrict__ owned = nullptr;

  __device__ __forceinline__ bool is_owned(std::uint32_t m) const { return !owned || owned[m]; }
  // Present here and this rank's: its contacts and forces are evaluated and summed here.
  __device__ __forceinline__ bool evaluated(std::uint32_t m) const {
    return slot[m] != kNoSlot && is_owned(m);
  }
};

// Per body.
struct BodyArrays {
  const std::uint32_t* __restrict__ member_begin = nullptr;  // body_count + 1
  const RigidBodyInertia* __restrict__ inertia = nullptr;
  BodyLoad* __restrict__ fluid_load = nullptr;
  BodyLoad* __restrict__ contact_load = nullptr;  // also the DEM load kept for the next step
  float* __restrict__ contact_weight = nullptr;
  float* __restrict__ mass_per_contact = nullptr;
  float* __restrict__ near_weight = nullptr;
  float* __restrict__ time_step_mass = nullptr;  // mass / max(1, near weight): the step bound
  std::uint32_t count = 0;
};

// The contact candidates of the members (physics/dem/contact_candidates.hpp): compressed rows
// [begin[m], begin[m+1]) of particle slots and periodic images, each member's position when they
// were gathered, and a device flag, 1 while every member is within kCandidateMargin dp of it
// (then the contact passes scan the candidates, else they walk the cells: the same result).
struct CandidateArrays {
  const std::uint32_t* __restrict__ begin = nullptr;  // member_count + 1
  std::uint32_t* __restrict__ particles = nullptr;
  std::uint8_t* __restrict__ images = nullptr;
  Vector3d* __restrict__ built_at = nullptr;
  std::uint32_t* valid = nullptr;
  std::uint32_t capacity = 0;
  Vector3d period;

  __device__ __forceinline__ CandidateWalker walker(std::uint32_t member) const {
    return {particles, images, begin[member], begin[member + 1], period};
  }
};

// One thread per member: how many candidates it has (into counts[m]; counts[member_count] = 0,
// so that the exclusive scan of counts gives the row starts and the total).
__global__ void __launch_bounds__(kBlockSize)
    candidate_count_kernel(DeviceParticleView particles, CellNeighbourWalker walker, DemModel model,
                           MemberArrays members, std::uint32_t* __restrict__ counts) {
  const std::uint32_t m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m > members.count) return;
  std::uint32_t count = 0;
  if (m < members.count && members.evaluated(m)) {
    for_each_contact_candidate(members.slot[m], particles, walker, model,
                               [&](std::uint32_t, std::uint8_t) { ++count; });
  }
  counts[m] = count;
}

// One thread per member: its candidates written into its row, and where it stands now. When the
// rows do not fit the capacity nothing is written and the flag stays 0 (the passes walk the
// cells; the host grows the arrays from the total left in the counters).
__global__ void __launch_bounds__(kBlockSize)
    candidate_fill_kernel(DeviceParticleView particles, CellNeighbourWalker walker, DemModel model,
                          MemberArrays members, CandidateArrays candidates,
                          StepCounters* counters) {
  const std::uint32_t m = blockIdx.x * blockDim.x + threadIdx.x;
  const std::uint32_t total = candidates.begin[members.count];
  if (m == 0) {
    counters->contact_candidates = total;
    *candidates.valid = total <= candidates.capacity ? 1u : 0u;
  }
  if (m >= members.count || total > candidates.capacity) return;
  const std::uint32_t slot = members.slot[m];
  if (slot == kNoSlot) return;
  // Every member here is checked against the margin (place_members_kernel), its rows only when
  // it is evaluated here (candidate_count_kernel counted none for the others).
  candidates.built_at[m] = particles.position(slot);
  if (!members.is_owned(m)) return;
  std::uint32_t next = candidates.begin[m];
  for_each_contact_candidate(slot, particles, walker, model,
                             [&](std::uint32_t j, std::uint8_t image) {
                               candidates.particles[next] = j;
                               candidates.images[next] = image;
                               ++next;
                             });
}

// After each sort: member -> particle slot (the slots were set to kNoSlot before) and, on several
// ranks (`halo` and `owned` not null; `owned` was cleared), which members this rank owns.
__global__ void member_slots_kernel(const std::uint32_t* __restrict__ kinds,
                                    const std::uint32_t* __restrict__ ids, std::uint32_t count,
                                    std::uint32_t first_member_id, std::uint32_t member_count,
                                    std::uint32_t* __restrict__ slots,
                                    const std::uint8_t* __restrict__ halo,
                                    std::uint8_t* __restrict__ owned) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count || particle_type(kinds[i]) != ParticleType::body) return;
  const std::uint32_t member = ids[i] - first_member_id;
  if (member >= member_count) return;
  slots[member] = i;
  if (owned) owned[member] = halo[i] == kOwned ? 1 : 0;
}

// The first half of every contact evaluation, one thread per member: its contact weights alone
// (count_dem_contacts), so that each body's mass per contact is known before any force
// (OpenmpRigidBodies::count_pass).
__global__ void __launch_bounds__(kBlockSize)
    contact_count_kernel(DeviceParticleView particles, CellNeighbourWalker walker, DemModel model,
                         MemberArrays members, CandidateArrays candidates) {
  const std::uint32_t m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= members.count) return;
  const std::uint32_t slot = members.slot[m];
  DemContactCount count;
  if (members.evaluated(m)) {
    count = *candidates.valid ? count_dem_contacts(slot, particles, candidates.walker(m), model)
                              : count_dem_contacts(slot, particles, walker, model);
  }
  members.contact_weight[m] = count.touching;
  members.near_weight[m] = count.near;
}

__device__ __forceinline__ void atomic_min_positive(float* address, float value) {
  atomicMin(reinterpret_cast<int*>(address), __float_as_int(value));
}

struct MinimumOperation {
  __device__ __forceinline__ float operator()(float a, float b) const { return a < b ? a : b; }
};

// One thread per member. With `rates` (the start pass): the fluid force m_a * dv_a/dt from the
// rates pass. With `contacts`: compute_dem_contacts at the particle, springs advanced by
// `spring_dt`, committed into `history_out` with `commit_dt` (< 0: nothing written); the
// contact time step joins the step's minimum, overflow is counted (CPU: compute_rates and
// OpenmpRigidBodies::contact_pass).
__global__ void __launch_bounds__(kBlockSize)
    member_pass_kernel(DeviceParticleView particles, CellNeighbourWalker walker, DemModel model,
                       MemberArrays members, CandidateArrays candidates,
                       const float4* __restrict__ rates, float body_particle_mass, bool contacts,
                       const ContactRecord* __restrict__ history_in,
                       ContactRecord* __restrict__ history_out, float spring_dt, float commit_dt,
                       StepCounters* counters) {
  const std::uint32_t m = blockIdx.x * blockDim.x + threadIdx.x;
  float time_step = 3.0e38f;
  if (m < members.count) {
    const std::uint32_t slot = members.slot[m];
    if (!members.evaluated(m)) {  // the particle left the run, or another rank owns it
      if (rates) members.fluid_force[m] = {0.0f, 0.0f, 0.0f};
      if (contacts) {
        members.contact_force[m] = {0.0f, 0.0f, 0.0f};
        members.contact_weight[m] = 0.0f;
        if (commit_dt >= 0.0f) {
          for (int k = 0; k < kContactCapacity; ++k)
            history_out[static_cast<std::size_t>(m) * kContactCapacity + k] = ContactRecord{};
        }
      }
    } else {
      if (rates) {
        const float4 rate = rates[slot];
        members.fluid_force[m] = body_particle_mass * Vector3f{rate.x, rate.y, rate.z};
      }
      if (contacts) {
        const std::size_t first = static_cast<std::size_t>(m) * kContactCapacity;
        const DemParticleResult result =
            *candidates.valid
                ? compute_dem_contacts(slot, particles, candidates.walker(m), model,
                                       history_in + first, history_out + first, spring_dt,
                                       commit_dt)
                : compute_dem_contacts(slot, particles, walker, model, history_in + first,
                                       history_out + first, spring_dt, commit_dt);
        members.contact_force[m] = result.force;
        members.contact_weight[m] = result.contact_weight;
        time_step = result.time_step;
        if (result.overflow) atomicAdd(&counters->contact_overflow, 1ull * result.overflow);
      }
    }
  }
  if (!contacts) return;  // uniform over the launch
  using BlockReduce = cub::BlockReduce<float, kBlockSize>;
  __shared__ typename BlockReduce::TempStorage storage;
  const float block_minimum = BlockReduce(storage).Reduce(time_step, MinimumOperation());
  if (threadIdx.x == 0 && block_minimum < 3.0e38f)
    atomic_min_positive(&counters->minimum_contact_time_step, block_minimum);
}

__device__ __forceinline__ double warp_sum(double value) {
  for (int offset = 16; offset > 0; offset >>= 1)
    value += __shfl_down_sync(0xffffffffu, value, offset);
  return value;
}

__device__ __forceinline__ Vector3d warp_sum(const Vector3d& value) {
  return {warp_sum(value.x), warp_sum(value.y), warp_sum(value.z)};
}

// One warp per body: the member forces of the bodies posed at `states` (torque arms from the
// offsets) summed, in double, into `sums` (kLoadSums per body: fluid force, fluid torque, contact
// force, contact torque, contact weight); body_loads_finish_kernel makes the loads of them, after
// the ranks have added theirs (OpenmpRigidBodies::sum_loads). Only the members this rank owns
// count.
constexpr int kBodiesPerBlock = kBlockSize / 32;
constexpr int kLoadSums = 13;
constexpr int kMassSums = 2;

__device__ __forceinline__ void store_sum(double* sums, int k, const Vector3d& value) {
  sums[k] = value.x;
  sums[k + 1] = value.y;
  sums[k + 2] = value.z;
}

__device__ __forceinline__ Vector3d load_sum(const double* sums, int k) {
  return {sums[k], sums[k + 1], sums[k + 2]};
}

__global__ void __launch_bounds__(kBlockSize)
    body_loads_kernel(const RigidBodyState* __restrict__ states, MemberArrays members,
                      BodyArrays bodies, bool with_fluid, bool with_contacts,
                      double* __restrict__ sums) {
  const std::uint32_t b = blockIdx.x * kBodiesPerBlock + threadIdx.x / 32;
  const int lane = threadIdx.x % 32;
  if (b >= bodies.count) return;  // whole warps leave together
  const Quaternion orientation = states[b].orientation;
  Vector3d fluid_force{0, 0, 0}, fluid_torque{0, 0, 0};
  Vector3d contact_force{0, 0, 0}, contact_torque{0, 0, 0};
  double weight = 0.0;
  const std::uint32_t end = bodies.member_begin[b + 1];
  for (std::uint32_t m = bodies.member_begin[b] + lane; m < end; m += 32) {
    if (!members.is_owned(m)) continue;  // another rank's
    const Vector3d arm = member_arm(orientation, members.offsets[m]);
    if (with_fluid) {
      const Vector3d force = to_double(members.fluid_force[m]);
      fluid_force += force;
      fluid_torque += cross(arm, force);
    }
    if (with_contacts) {
      const Vector3d force = to_double(members.contact_force[m]);
      contact_force += force;
      contact_torque += cross(arm, force);
      weight += members.contact_weight[m];
    }
  }
  double* sum = sums + static_cast<std::size_t>(kLoadSums) * b;
  if (with_fluid) {
    fluid_force = warp_sum(fluid_force);
    fluid_torque = warp_sum(fluid_torque);
    if (lane == 0) {
      store_sum(sum, 0, fluid_force);
      store_sum(sum, 3, fluid_torque);
    }
  }
  if (with_contacts) {
    contact_force = warp_sum(contact_force);
    contact_torque = warp_sum(contact_torque);
    weight = warp_sum(weight);
    if (lane == 0) {
      store_sum(sum, 6, contact_force);
      store_sum(sum, 9, contact_torque);
      sum[12] = weight;
    }
  }
}

// One thread per body: the loads from body_loads_kernel's sums; with contacts also the contact
// weight and the mass per contact of the next evaluation.
__global__ void body_loads_finish_kernel(const double* __restrict__ sums, BodyArrays bodies,
                                         bool with_fluid, bool with_contacts) {
  const std::uint32_t b = blockIdx.x * blockDim.x + threadIdx.x;
  if (b >= bodies.count) return;
  const double* sum = sums + static_cast<std::size_t>(kLoadSums) * b;
  if (with_fluid) bodies.fluid_load[b] = {load_sum(sum, 0), load_sum(sum, 3)};
  if (with_contacts) {
    const double weight = sum[12];
    bodies.contact_load[b] = {load_sum(sum, 6), load_sum(sum, 9)};
    bodies.contact_weight[b] = static_cast<float>(weight);
    bodies.mass_per_contact[b] = body_mass_per_contact(bodies.inertia[b].mass, weight);
  }
}

// One warp per body: the contact and near weights of the members this rank owns summed into
// `sums` (kMassSums per body); body_masses_finish_kernel makes the masses per contact of them
// (OpenmpRigidBodies::update_masses_per_contact).
__global__ void __launch_bounds__(kBlockSize)
    body_masses_kernel(MemberArrays members, BodyArrays bodies, double* __restrict__ sums) {
  const std::uint32_t b = blockIdx.x * kBodiesPerBlock + threadIdx.x / 32;
  const int lane = threadIdx.x % 32;
  if (b >= bodies.count) return;  // whole warps leave together
  double weight = 0.0, near = 0.0;
  const std::uint32_t end = bodies.member_begin[b + 1];
  for (std::uint32_t m = bodies.member_begin[b] + lane; m < end; m += 32) {
    if (!members.is_owned(m)) continue;
    weight += members.contact_weight[m];
    near += members.near_weight[m];
  }
  weight = warp_sum(weight);
  near = warp_sum(near);
  if (lane == 0) {
    sums[kMassSums * static_cast<std::size_t>(b)] = weight;
    sums[kMassSums * static_cast<std::size_t>(b) + 1] = near;
  }
}

__global__ void body_masses_finish_kernel(const double* __restrict__ sums, BodyArrays bodies) {
  const std::uint32_t b = blockIdx.x * blockDim.x + threadIdx.x;
  if (b >= bodies.count) return;
  const double weight = sums[kMassSums * static_cast<std::size_t>(b)];
  const double near = sums[kMassSums * static_cast<std::size_t>(b) + 1];
  const double mass = bodies.inertia[b].mass;
  bodies.contact_weight[b] = static_cast<float>(weight);
  bodies.near_weight[b] = static_cast<float>(near);
  bodies.mass_per_contact[b] = body_mass_per_contact(mass, weight);
  bodies.time_step_mass[b] = body_mass_per_contact(mass, near);
}

// One thread per body: the half state of a symplectic (sub-)step from `start` with the loads of
// `start` (fluid + contact + gravity).
__global__ void body_half_kernel(const RigidBodyState* __restrict__ start, BodyArrays bodies,
                                 Vector3d gravity, double dt, RigidBodyState* __restrict__ half) {
  const std::uint32_t b = blockIdx.x * blockDim.x + threadIdx.x;
  if (b >= bodies.count) return;
  const RigidBodyInertia& inertia = bodies.inertia[b];
  const BodyLoad load =
      total_body_load(bodies.fluid_load[b], bodies.contact_load[b], inertia.mass, gravity);
  half[b] = rigid_body_half_state(start[b], inertia, load, dt);
}

// One thread per body: the full (sub-)step with the loads at `half`; `end` may alias `start`.
// `wrap`: the last one of the step, whose centres stay inside periodic axes.
__global__ void body_full_kernel(const RigidBodyState* start, const RigidBodyState* half,
                                 BodyArrays bodies, Vector3d gravity, double dt, bool wrap,
                                 ParticleLimits limits, RigidBodyState* end) {
  const std::uint32_t b = blockIdx.x * blockDim.x + threadIdx.x;
  if (b >= bodies.count) return;
  const RigidBodyInertia& inertia = bodies.inertia[b];
  const BodyLoad load =
      total_body_load(bodies.fluid_load[b], bodies.contact_load[b], inertia.mass, gravity);
  RigidBodyState next = rigid_body_full_step(start[b], half[b], inertia, load, dt);
  if (wrap) {
    wrap_or_check_axis(next.centre.x, limits.domain_min.x, limits.domain_max.x, limits.periodic[0]);
    wrap_or_check_axis(next.centre.y, limits.domain_min.y, limits.domain_max.y, limits.periodic[1]);
    wrap_or_check_axis(next.centre.z, limits.domain_min.z, limits.domain_max.z, limits.periodic[2]);
  }
  end[b] = next;
}

// One thread per member: the body particle placed where its body is, with the rigid velocity
// (density kept), periodic axes wrapped; `check`: then the particle checks of the step's end.
// A member further than kCandidateMargin dp from where the candidates were gathered clears
// their flag.
__global__ void place_members_kernel(const RigidBodyState* __restrict__ states,
                                     MemberArrays members, CandidateArrays candidates, float dp,
                                     const std::uint32_t* __restrict__ kinds, ParticleLimits limits,
                                     bool check, Vector3d* __restrict__ positions,
                                     float4* __restrict__ velocity_density,
                                     std::uint8_t* __restrict__ flags, StepCounters* counters) {
  const std::uint32_t m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= members.count) return;
  const std::uint32_t slot = members.slot[m];
  if (slot == kNoSlot) return;
  const std::uint32_t kind = kinds[slot];
  const MemberPose pose = rigid_member_pose(states[particle_body_index(kind)], members.offsets[m]);
  Vector3d position = pose.position;
  wrap_or_check_axis(position.x, limits.domain_min.x, limits.domain_max.x, limits.periodic[0]);
  wrap_or_check_axis(position.y, limits.domain_min.y, limits.domain_max.y, limits.periodic[1]);
  wrap_or_check_axis(position.z, limits.domain_min.z, limits.domain_max.z, limits.periodic[2]);
  const float density = velocity_density[slot].w;
  Vector3f velocity = pose.velocity;
  ParticleStatus status = ParticleStatus::ok;
  // The owner checks its members (a halo copy's status is its owner's to report).
  const bool checked = check && members.is_owned(m);
  if (checked) status = check_particle(limits, kind, position, velocity, density);
  positions[slot] = position;
  velocity_density[slot] = make_float4(velocity.x, velocity.y, velocity.z, density);
  if (*candidates.valid && !within_candidate_margin(position, candidates.built_at[m], dp))
    *candidates.valid = 0u;
  if (checked) record_status(status, slot, flags, counters);
}

// Several ranks: the springs of the listed members (kContactCapacity records each) into a packed
// array, one thread per record, and back (CudaRigidBodies::move_springs).
__global__ void gather_springs_kernel(const ContactRecord* __restrict__ history,
                                      const std::uint32_t* __restrict__ members, std::size_t count,
                                      ContactRecord* __restrict__ packed) {
  const std::size_t r = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (r >= count * kContactCapacity) return;
  const std::size_t member = members[r / kContactCapacity];
  packed[r] = history[member * kContactCapacity + r % kContactCapacity];
}

__global__ void scatter_springs_kernel(const ContactRecord* __restrict__ packed,
                                       const std::uint32_t* __restrict__ members, std::size_t count,
                                       ContactRecord* __restrict__ history) {
  const std::size_t r = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (r >= count * kContactCapacity) return;
  const std::size_t member = members[r / kContactCapacity];
  history[member * kContactCapacity + r % kContactCapacity] = packed[r];
}

}  // namespace scree::cuda
