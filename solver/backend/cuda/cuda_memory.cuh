// Device memory of the CUDA backend: bytes per particle, CUB's sort scratch, and what its memory
// messages print (GiB, the device's name). plan_cuda_memory (cuda_backend.hpp) is defined in
// cuda_memory.cu; the backend (cuda_backend.cu) allocates what it plans.
#pragma once

#include <cuda_runtime.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cub/device/device_radix_sort.cuh>
#include <limits>
#include <string>

#include "solver/backend/cuda/cuda_check.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/physics/vector3.hpp"

namespace scree::cuda {

inline constexpr std::size_t kStateBytes = sizeof(Vector3d) + sizeof(float4);
inline std::size_t per_particle_bytes(const SolverSettings& settings) {
  std::size_t bytes = 2 * kStateBytes + 2 * sizeof(std::uint32_t) + 4 * sizeof(std::uint32_t) +
                      sizeof(std::uint8_t);
  if (settings.step_algorithm == StepAlgorithm::verlet) bytes += sizeof(float4);
  return bytes;
}

inline int key_bits(std::uint32_t cell_count) {  // keys go up to cell_count (the flagged particles)
  int bits = 1;
  while (bits < 32 && (std::uint64_t{1} << bits) <= cell_count) ++bits;
  return bits;
}

inline std::size_t sort_scratch_bytes(std::size_t count, std::uint32_t cell_count) {
  const int items = static_cast<int>(std::min<std::size_t>(
      std::max<std::size_t>(count, 1), static_cast<std::size_t>(std::numeric_limits<int>::max())));
  cub::DoubleBuffer<std::uint32_t> keys(nullptr, nullptr);
  cub::DoubleBuffer<std::uint32_t> values(nullptr, nullptr);
  std::size_t bytes = 0;
  SCREE_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, bytes, keys, values, items, 0,
                                                   key_bits(cell_count)));
  return bytes;
}

inline std::string gibibytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f GiB",
                static_cast<double>(bytes) / (1024.0 * 1024 * 1024));
  return text;
}

inline std::string device_name() {
  int device = 0;
  cudaDeviceProp properties{};
  if (cudaGetDevice(&device) != cudaSuccess ||
      cudaGetDeviceProperties(&properties, device) != cudaSuccess) {
    return "the GPU";
  }
  return properties.name;
}

}  // namespace scree::cuda
