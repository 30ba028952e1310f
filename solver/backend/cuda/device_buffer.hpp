// RAII device memory: plain cudaMalloc (never managed memory), freed in the destructor, movable,
// not copyable. Every buffer adds its size to a counter so the backend can report the device
// bytes it really holds.
#pragma once

#include <cuda_runtime.h>

#include <cstddef>
#include <utility>

#include "solver/backend/cuda/cuda_check.hpp"

namespace scree::cuda {

template <class T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  DeviceBuffer(std::size_t count, std::size_t* allocated_bytes) {
    allocate(count, allocated_bytes);
  }
  ~DeviceBuffer() { release(); }
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  DeviceBuffer(DeviceBuffer&& other) noexcept { swap(other); }
  DeviceBuffer& operator=(DeviceBuffer&& other) noexcept {
    if (this != &other) {
      release();
      swap(other);
    }
    return *this;
  }

  void allocate(std::size_t count, std::size_t* allocated_bytes) {
    release();
    if (count == 0) return;
    void* pointer = nullptr;
    SCREE_CUDA_CHECK(cudaMalloc(&pointer, count * sizeof(T)));
    data_ = static_cast<T*>(pointer);
    count_ = count;
    counter_ = allocated_bytes;
    if (counter_) *counter_ += bytes();
  }

  void release() noexcept {
    if (data_) {
      cudaFree(data_);  // no throw from a destructor; a failed free leaves nothing to undo
      if (counter_) *counter_ -= bytes();
    }
    data_ = nullptr;
    count_ = 0;
    counter_ = nullptr;
  }

  void swap(DeviceBuffer& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(count_, other.count_);
    std::swap(counter_, other.counter_);
  }

  T* data() const { return data_; }
  std::size_t size() const { return count_; }
  std::size_t bytes() const { return count_ * sizeof(T); }

 private:
  T* data_ = nullptr;
  std::size_t count_ = 0;
  std::size_t* counter_ = nullptr;
};

}  // namespace scree::cuda
