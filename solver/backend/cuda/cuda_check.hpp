// Error checking for every CUDA runtime call and kernel launch: a failure becomes a
// std::runtime_error naming the call, the file and the line.
#pragma once

#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

namespace scree::cuda {

[[noreturn]] inline void throw_cuda_error(cudaError_t error, const char* what, const char* file,
                                          int line) {
  throw std::runtime_error(std::string("CUDA error at ") + file + ":" + std::to_string(line) +
                           ": " + what + " failed: " + cudaGetErrorName(error) + " (" +
                           cudaGetErrorString(error) + ")");
}

inline void check(cudaError_t error, const char* what, const char* file, int line) {
  if (error != cudaSuccess) throw_cuda_error(error, what, file, line);
}

}  // namespace scree::cuda

// Wraps a runtime call: SCREE_CUDA_CHECK(cudaMemcpy(...)).
#define SCREE_CUDA_CHECK(call) ::scree::cuda::check((call), #call, __FILE__, __LINE__)
// After a kernel launch: launch-configuration errors and (asynchronous) faults seen so far.
#define SCREE_CUDA_CHECK_LAUNCH(name) \
  ::scree::cuda::check(cudaGetLastError(), "launch of " name, __FILE__, __LINE__)
