// Domain decomposition on the GPU (rank_exchange.hpp, docs/distributed.md): the CUDA backend's
// side of the per-step exchange of migrants and halo, staged through pinned host memory. Before
// each step's sort:
//   1. mark_outgoing_kernel: every particle that leaves the device is flagged for removal (the
//      sort drops it): last step's halo copies, the particles the checks flagged, and the owned
//      particles outside the exchange's interior (ExchangeInterior), which are also selected;
//   2. the selected ones are listed in index order (CUB DeviceSelect::Flagged), gathered into
//      packed arrays and copied into pinned host memory (download_listed);
//   3. RankExchange::exchange sorts them out on the host (MPI): those that stay, the migrants
//      received, the new halo;
//   4. upload() writes that set behind the particles kept on the device; the sort follows.
// So only the particles within a halo width of a cut cross PCIe each step; every
// kRebalanceInterval steps, when the exchange may move the cuts, every owned particle does
// (interior.everything) and the upload replaces the device's particles.
// The MPI library need not be CUDA-aware: it only ever sees host memory.
#pragma once

#include <cuda_runtime.h>

#include <algorithm>
#include <cstdint>
#include <cub/block/block_reduce.cuh>
#include <cub/device/device_select.cuh>
#include <vector>

#include "solver/backend/cuda/cuda_check.hpp"
#include "solver/backend/cuda/device_buffer.hpp"
#include "solver/backend/cuda/step_kernels.cuh"
#include "solver/backend/rank_exchange.hpp"
#include "solver/particles/particle_state.hpp"

namespace scree::cuda {

// The flag that removes a particle at the next sort (any non-zero status does).
constexpr std::uint8_t kLeavesDevice = 0xff;

// p's coordinate on the interior's axis.
__device__ __forceinline__ double interior_coordinate(const Vector3d& p,
                                                      const ExchangeInterior& interior) {
  return component(p, interior.axis);
}

// Whether p lies outside the interior.
__device__ __forceinline__ bool outside_interior(const Vector3d& p,
                                                 const ExchangeInterior& interior) {
  const double c = interior_coordinate(p, interior);
  return !(c >= interior.lower && c < interior.upper);
}

// Selects (selected[i] = 1, indices[i] = i) the owned, unflagged particles outside the interior
// (all of them with `everything`) and flags every particle that leaves the device.
__global__ void mark_outgoing_kernel(const Vector3d* __restrict__ positions,
                                     const std::uint8_t* __restrict__ halo, std::uint32_t count,
                                     ExchangeInterior interior, std::uint8_t* __restrict__ flags,
                                     std::uint8_t* __restrict__ selected,
                                     std::uint32_t* __restrict__ indices) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  indices[i] = i;
  const Vector3d& p = positions[i];
  const bool owned = halo[i] == 0 && flags[i] == 0;
  const bool outside = interior.everything || outside_interior(p, interior);
  selected[i] = owned && outside ? 1 : 0;
  if (!owned || outside) flags[i] = kLeavesDevice;
}

// An overlapped exchange (cuda_backend.cu, docs/distributed.md "Overlap") splits the half-step
// pass by the start positions: group 1, the owned particles within `margin` of the interior's
// boundaries or outside it (computed first, then handed over); group 0, the owned particles
// further inside (computed while the messages travel); group 2, the halo.
constexpr std::uint8_t kInsideGroup = 0;
constexpr std::uint8_t kNearCutGroup = 1;
constexpr std::uint8_t kHaloGroup = 2;
__global__ void mark_groups_kernel(const Vector3d* __restrict__ positions,
                                   const std::uint8_t* __restrict__ halo, std::uint32_t count,
                                   ExchangeInterior interior, double margin,
                                   std::uint8_t* __restrict__ group) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  const double c = interior_coordinate(positions[i], interior);
  const bool inside = c >= interior.lower + margin && c < interior.upper - margin;
  group[i] = halo[i] ? kHaloGroup : (inside ? kInsideGroup : kNearCutGroup);
}

// Selects (selected[i] = 1, indices[i] = i) the particles of group `wanted` that end the step
// unflagged, finite and outside the interior: for the near-cut group those the exchange takes
// (mark_outgoing_kernel's selection, restricted to the group); for the inside group those that
// moved further than the margin (none may). `escaped` counts them.
__global__ void select_leaving_kernel(const Vector3d* __restrict__ positions,
                                      const std::uint8_t* __restrict__ flags,
                                      const std::uint8_t* __restrict__ group, std::uint8_t wanted,
                                      std::uint32_t count, ExchangeInterior interior,
                                      std::uint8_t* __restrict__ selected,
                                      std::uint32_t* __restrict__ indices,
                                      std::uint32_t* __restrict__ escaped) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  const Vector3d& p = positions[i];
  const bool finite = isfinite(p.x) && isfinite(p.y) && isfinite(p.z);
  const bool leaves =
      group[i] == wanted && flags[i] == 0 && finite && outside_interior(p, interior);
  if (selected) {
    indices[i] = i;
    selected[i] = leaves ? 1 : 0;
  }
  if (leaves && escaped) atomicAdd(escaped, 1u);
}

// max |v| over the owned particles (the halo-motion check); `maximum` starts at 0.
__global__ void maximum_owned_speed_kernel(const float4* __restrict__ velocity_density,
                                           const std::uint8_t* __restrict__ halo,
                                           std::uint32_t count, float* maximum) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  float speed = 0.0f;
  if (i < count && halo[i] == 0) {
    const float4 v = velocity_density[i];
    speed = norm(Vector3f{v.x, v.y, v.z});
    if (!(speed >= 0.0f)) speed = 0.0f;  // NaN: the checks report it
  }
  using BlockReduce = cub::BlockReduce<float, kBlockSize>;
  __shared__ typename BlockReduce::TempStorage storage;
  const float block_speed = BlockReduce(storage).Reduce(speed, MaximumOperation());
  if (threadIdx.x == 0) atomic_max_non_negative(maximum, block_speed);
}

// Page-locked host memory (cudaHostAlloc), grown on demand, never shrunk; mapped, so that a
// kernel may write into it (device_pointer) without a device-side staging array.
template <class T>
class PinnedBuffer {
 public:
  PinnedBuffer() = default;
  ~PinnedBuffer() { release(); }
  PinnedBuffer(const PinnedBuffer&) = delete;
  PinnedBuffer& operator=(const PinnedBuffer&) = delete;

  T* reserve(std::size_t count) {
    if (count > capacity_) {
      release();
      void* pointer = nullptr;
      SCREE_CUDA_CHECK(cudaHostAlloc(&pointer, count * sizeof(T), cudaHostAllocMapped));
      data_ = static_cast<T*>(pointer);
      capacity_ = count;
    }
    return data_;
  }
  // The device's address of the buffer (after reserve).
  T* device_pointer() const {
    void* pointer = nullptr;
    SCREE_CUDA_CHECK(cudaHostGetDevicePointer(&pointer, data_, 0));
    return static_cast<T*>(pointer);
  }

 private:
  void release() noexcept {
    if (data_) cudaFreeHost(data_);
    data_ = nullptr;
    capacity_ = 0;
  }
  T* data_ = nullptr;
  std::size_t capacity_ = 0;
};

// The device arrays an exchange reads and writes (the backend's, `capacity` entries each).
struct StagedArrays {
  Vector3d* positions;
  float4* velocity_density;
  std::uint32_t* kinds;
  std::uint32_t* ids;
  float4* previous;  // Verlet's (v, rho)^{n-1}; null for the symplectic scheme
  std::uint8_t* flags;
  std::uint8_t* halo;
};

// Scratch the exchange may use (free between the last step and the sort): packed targets for
// the gathers, two index arrays and a byte per particle.
struct StagingScratch {
  Vector3d* positions;
  float4* velocity_density;
  std::uint32_t* kinds;
  std::uint32_t* ids;
  std::uint32_t* indices;
  std::uint32_t* list;
  std::uint8_t* selected;
  std::uint32_t* listed_count;
};

class RankStaging {
 public:
  // CUB's scratch for listing up to `capacity` particles.
  std::size_t select_scratch_bytes(std::size_t capacity) const {
    std::size_t bytes = 0;
    SCREE_CUDA_CHECK(cub::DeviceSelect::Flagged(
        nullptr, bytes, static_cast<const std::uint32_t*>(nullptr),
        static_cast<const std::uint8_t*>(nullptr), static_cast<std::uint32_t*>(nullptr),
        static_cast<std::uint32_t*>(nullptr), static_cast<int>(capacity)));
    return bytes;
  }

  // The indices i with scratch.selected[i] != 0, in order, into scratch.list; their number.
  static std::uint32_t list_selected(const StagingScratch& scratch, std::uint32_t count,
                                     void* select_scratch, std::size_t select_scratch_bytes) {
    SCREE_CUDA_CHECK(cub::DeviceSelect::Flagged(select_scratch, select_scratch_bytes,
                                                scratch.indices, scratch.selected, scratch.list,
                                                scratch.listed_count, static_cast<int>(count)));
    std::uint32_t listed = 0;
    SCREE_CUDA_CHECK(
        cudaMemcpy(&listed, scratch.listed_count, sizeof(listed), cudaMemcpyDeviceToHost));
    return listed;
  }

  // Steps 1 and 2: the particles leaving the device into `outgoing` (index order).
  void download_listed(const StagedArrays& arrays, std::uint32_t count,
                       const ExchangeInterior& interior, const StagingScratch& scratch,
                       void* select_scratch, std::size_t select_scratch_bytes,
                       ParticleState& outgoing) {
    const bool verlet = arrays.previous != nullptr;
    outgoing.resize(0, verlet);
    if (count == 0) return;
    mark_outgoing(arrays, count, interior, scratch);
    const std::uint32_t listed =
        list_selected(scratch, count, select_scratch, select_scratch_bytes);
    outgoing.resize(listed, verlet);
    if (listed == 0) return;
    // The sort's gather (target[k] = source[list[k]]) packs them.
    reorder_kernel<<<block_count(listed), kBlockSize>>>(
        scratch.list, listed, arrays.positions, arrays.velocity_density, arrays.kinds, arrays.ids,
        scratch.positions, scratch.velocity_density, scratch.kinds, scratch.ids);
    SCREE_CUDA_CHECK_LAUNCH("reorder_kernel");
    float4* packed = packed_.reserve(listed);
    copy_to_host(outgoing.position.data(), scratch.positions, listed);
    copy_to_host(outgoing.kind.data(), scratch.kinds, listed);
    copy_to_host(outgoing.id.data(), scratch.ids, listed);
    download_packed(packed, scratch.velocity_density, listed);
    unpack(packed, listed, outgoing.velocity, outgoing.density);
    if (verlet) {
      reorder_float4_kernel<<<block_count(listed), kBlockSize>>>(
          scratch.list, listed, arrays.previous, scratch.velocity_density);
      SCREE_CUDA_CHECK_LAUNCH("reorder_float4_kernel");
      download_packed(packed, scratch.velocity_density, listed);
      unpack(packed, listed, outgoing.previous_velocity, outgoing.previous_density);
    }
  }

  // An overlapped exchange (symplectic), after the near-cut group's half-step pass: the group's
  // particles that leave the device, as download_listed would list them at the next step's start
  // (index order), gathered straight into mapped pinned memory: the device's spare arrays hold
  // the half state that the inside group's pass still reads.
  void download_leaving_group(const StagedArrays& arrays, std::uint32_t count,
                              const ExchangeInterior& interior, const std::uint8_t* group,
                              const StagingScratch& scratch, void* select_scratch,
                              std::size_t select_scratch_bytes, ParticleState& outgoing) {
    outgoing.resize(0, false);
    if (count == 0) return;
    select_leaving_kernel<<<block_count(count), kBlockSize>>>(
        arrays.positions, arrays.flags, group, kNearCutGroup, count, interior, scratch.selected,
        scratch.indices, nullptr);
    SCREE_CUDA_CHECK_LAUNCH("select_leaving_kernel");
    const std::uint32_t listed =
        list_selected(scratch, count, select_scratch, select_scratch_bytes);
    outgoing.resize(listed, false);
    if (listed == 0) return;
    Vector3d* positions = leaving_positions_.reserve(listed);
    float4* packed = leaving_packed_.reserve(listed);
    std::uint32_t* kinds = leaving_kinds_.reserve(listed);
    std::uint32_t* ids = leaving_ids_.reserve(listed);
    reorder_kernel<<<block_count(listed), kBlockSize>>>(
        scratch.list, listed, arrays.positions, arrays.velocity_density, arrays.kinds, arrays.ids,
        leaving_positions_.device_pointer(), leaving_packed_.device_pointer(),
        leaving_kinds_.device_pointer(), leaving_ids_.device_pointer());
    SCREE_CUDA_CHECK_LAUNCH("reorder_kernel");
    SCREE_CUDA_CHECK(cudaStreamSynchronize(0));
    std::copy(positions, positions + listed, outgoing.position.begin());
    std::copy(kinds, kinds + listed, outgoing.kind.begin());
    std::copy(ids, ids + listed, outgoing.id.begin());
    unpack(packed, listed, outgoing.velocity, outgoing.density);
  }

  // After the inside group's pass: how many of its particles left the interior (none may: the
  // exchange handed over before they moved did not take them).
  std::uint32_t count_escaped(const StagedArrays& arrays, std::uint32_t count,
                              const ExchangeInterior& interior, const std::uint8_t* group,
                              std::uint32_t* counter) {
    if (count == 0) return 0;
    SCREE_CUDA_CHECK(cudaMemsetAsync(counter, 0, sizeof(std::uint32_t)));
    select_leaving_kernel<<<block_count(count), kBlockSize>>>(arrays.positions, arrays.flags, group,
                                                              kInsideGroup, count, interior,
                                                              nullptr, nullptr, counter);
    SCREE_CUDA_CHECK_LAUNCH("select_leaving_kernel");
    std::uint32_t escaped = 0;
    SCREE_CUDA_CHECK(cudaMemcpy(&escaped, counter, sizeof(escaped), cudaMemcpyDeviceToHost));
    return escaped;
  }

  // Step 1: what leaves the device flagged, the owned particles outside the interior selected
  // (alone at the start of the step after an overlapped exchange: the particles that
  // download_leaving_group handed over and the old halo are flagged to leave at the sort).
  void mark_outgoing(const StagedArrays& arrays, std::uint32_t count,
                     const ExchangeInterior& interior, const StagingScratch& scratch) {
    if (count == 0) return;
    mark_outgoing_kernel<<<block_count(count), kBlockSize>>>(arrays.positions, arrays.halo, count,
                                                             interior, arrays.flags,
                                                             scratch.selected, scratch.indices);
    SCREE_CUDA_CHECK_LAUNCH("mark_outgoing_kernel");
  }

  // Step 4: `incoming` (halo[k] nonzero for the halo copies) into entries [offset, offset + size).
  void upload(const ParticleState& incoming, const std::vector<std::uint8_t>& halo,
              std::uint32_t offset, const StagedArrays& arrays) {
    const std::size_t count = incoming.size();
    if (count == 0) return;
    copy_to_device(arrays.positions + offset, incoming.position.data(), count);
    copy_to_device(arrays.kinds + offset, incoming.kind.data(), count);
    copy_to_device(arrays.ids + offset, incoming.id.data(), count);
    upload_packed(arrays.velocity_density + offset, pack(incoming.velocity, incoming.density),
                  count);
    if (arrays.previous) {
      upload_packed(arrays.previous + offset,
                    pack(incoming.previous_velocity, incoming.previous_density), count);
    }
    copy_to_device(arrays.halo + offset, halo.data(), count);
    SCREE_CUDA_CHECK(cudaMemset(arrays.flags + offset, 0, count));
  }

  // max |v| over the owned particles, from the device.
  double maximum_owned_speed(const float4* velocity_density, const std::uint8_t* halo,
                             std::uint32_t count) {
    if (count == 0) return 0.0;
    if (maximum_.size() == 0) maximum_.allocate(1, nullptr);
    SCREE_CUDA_CHECK(cudaMemset(maximum_.data(), 0, sizeof(float)));
    maximum_owned_speed_kernel<<<block_count(count), kBlockSize>>>(velocity_density, halo, count,
                                                                   maximum_.data());
    SCREE_CUDA_CHECK_LAUNCH("maximum_owned_speed_kernel");
    float speed = 0.0f;
    SCREE_CUDA_CHECK(cudaMemcpy(&speed, maximum_.data(), sizeof(speed), cudaMemcpyDeviceToHost));
    return speed;
  }

 private:
  // Device -> pinned -> pageable: the DMA runs at full speed from page-locked memory.
  template <class T>
  void copy_to_host(T* host, const T* device, std::size_t count) {
    auto* pinned = static_cast<T*>(static_cast<void*>(bytes_.reserve(count * sizeof(T))));
    SCREE_CUDA_CHECK(cudaMemcpy(pinned, device, count * sizeof(T), cudaMemcpyDeviceToHost));
    std::copy(pinned, pinned + count, host);
  }
  template <class T>
  void copy_to_device(T* device, const T* host, std::size_t count) {
    auto* pinned = static_cast<T*>(static_cast<void*>(bytes_.reserve(count * sizeof(T))));
    std::copy(host, host + count, pinned);
    SCREE_CUDA_CHECK(cudaMemcpy(device, pinned, count * sizeof(T), cudaMemcpyHostToDevice));
  }
  static void download_packed(float4* pinned, const float4* device, std::size_t count) {
    SCREE_CUDA_CHECK(cudaMemcpy(pinned, device, count * sizeof(float4), cudaMemcpyDeviceToHost));
  }
  static void upload_packed(float4* device, const float4* pinned, std::size_t count) {
    SCREE_CUDA_CHECK(cudaMemcpy(device, pinned, count * sizeof(float4), cudaMemcpyHostToDevice));
  }
  static void unpack(const float4* packed, std::size_t count, std::vector<Vector3f>& velocity,
                     std::vector<float>& density) {
    for (std::size_t k = 0; k < count; ++k) {
      velocity[k] = {packed[k].x, packed[k].y, packed[k].z};
      density[k] = packed[k].w;
    }
  }
  const float4* pack(const std::vector<Vector3f>& velocity, const std::vector<float>& density) {
    float4* packed = packed_.reserve(velocity.size());
    for (std::size_t k = 0; k < velocity.size(); ++k)
      packed[k] = make_float4(velocity[k].x, velocity[k].y, velocity[k].z, density[k]);
    return packed;
  }

  PinnedBuffer<unsigned char> bytes_;  // the staging area of every copy
  PinnedBuffer<float4> packed_;        // velocity and density packed as on the device
  // What download_leaving_group's gather writes.
  PinnedBuffer<Vector3d> leaving_positions_;
  PinnedBuffer<float4> leaving_packed_;
  PinnedBuffer<std::uint32_t> leaving_kinds_, leaving_ids_;
  DeviceBuffer<float> maximum_;
};

}  // namespace scree::cuda
