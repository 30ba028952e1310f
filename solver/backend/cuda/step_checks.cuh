// The end of a CUDA step: its counters read back and its lost or non-finite particles reported
// as the OpenMP backend reports them (OpenmpBackend::check_particles): the first non-finite
// particle (lowest index) stops the run; otherwise the particles the checks flagged, in index
// order, each with its state and the reason (particle_checks.hpp).
#pragma once

#include <cuda_runtime.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "solver/backend/backend.hpp"
#include "solver/backend/cuda/cuda_check.hpp"
#include "solver/backend/cuda/step_kernels.cuh"
#include "solver/backend/particle_checks.hpp"

namespace scree::cuda {

// The arrays the report reads, and free arrays (capacity entries each) it may write.
struct CheckedArrays {
  const Vector3d* positions;
  const float4* velocity_density;
  const std::uint32_t* ids;
  const std::uint8_t* flags;
  const StepCounters* counters;
  std::uint32_t* listed_count;  // one entry
  std::uint32_t* list;
  std::uint32_t* listed_ids;
  std::uint32_t* listed_flags;
  Vector3d* listed_positions;
  float4* listed_velocity_density;
};

template <class T>
void copy_from_device(T* host, const T* device, std::size_t count) {
  SCREE_CUDA_CHECK(cudaMemcpy(host, device, count * sizeof(T), cudaMemcpyDeviceToHost));
}

// Adds the step's findings among the first `count` particles to `report` (at `time`, the step's
// end).
inline void report_step_checks(const CheckedArrays& arrays, std::uint32_t count, double time,
                               StepReport& report) {
  if (count == 0) return;
  StepCounters counters{};
  copy_from_device(&counters, arrays.counters, 1);
  report.contact_overflow += counters.contact_overflow;
  if (counters.first_non_finite < count) {
    const std::uint32_t i = counters.first_non_finite;
    Vector3d position;
    float4 packed;
    copy_from_device(&position, arrays.positions + i, 1);
    copy_from_device(&packed, arrays.velocity_density + i, 1);
    copy_from_device(&report.non_finite_id, arrays.ids + i, 1);
    const Vector3f velocity{packed.x, packed.y, packed.z};
    report.non_finite = true;
    report.non_finite_position = position;
    report.non_finite_what = describe_non_finite(position, velocity, packed.w);
    return;
  }
  if (counters.flagged == 0) return;
  SCREE_CUDA_CHECK(cudaMemsetAsync(arrays.listed_count, 0, sizeof(std::uint32_t)));
  list_flagged_kernel<<<block_count(count), kBlockSize>>>(arrays.flags, count, arrays.list,
                                                          arrays.listed_count);
  SCREE_CUDA_CHECK_LAUNCH("list_flagged_kernel");
  std::uint32_t listed = 0;
  copy_from_device(&listed, arrays.listed_count, 1);
  std::vector<std::uint32_t> list(listed);
  copy_from_device(list.data(), arrays.list, listed);
  std::sort(list.begin(), list.end());
  SCREE_CUDA_CHECK(
      cudaMemcpy(arrays.list, list.data(), listed * sizeof(std::uint32_t), cudaMemcpyHostToDevice));
  gather_listed_kernel<<<block_count(listed), kBlockSize>>>(
      arrays.list, listed, arrays.positions, arrays.velocity_density, arrays.ids, arrays.flags,
      arrays.listed_positions, arrays.listed_velocity_density, arrays.listed_ids,
      arrays.listed_flags);
  SCREE_CUDA_CHECK_LAUNCH("gather_listed_kernel");
  std::vector<Vector3d> positions(listed);
  std::vector<float4> packed(listed);
  std::vector<std::uint32_t> ids(listed), flags(listed);
  copy_from_device(positions.data(), arrays.listed_positions, listed);
  copy_from_device(packed.data(), arrays.listed_velocity_density, listed);
  copy_from_device(ids.data(), arrays.listed_ids, listed);
  copy_from_device(flags.data(), arrays.listed_flags, listed);
  for (std::uint32_t k = 0; k < listed; ++k) {
    report.lost.push_back(make_lost_particle(ids[k], positions[k],
                                             {packed[k].x, packed[k].y, packed[k].z}, packed[k].w,
                                             time, flags[k]));
  }
}

}  // namespace scree::cuda
