// Optional per-phase timing of the CUDA step with CUDA events (nsys does not run on the device
// machines). Enabled by SCREE_CUDA_PHASE_TIMES=<file>: each step records one event per phase
// boundary; the intervals are summed per phase name and written to <file> when the backend is
// destroyed, with each phase's share of the summed time. Host waits (the two read-backs per step)
// show up in the phase that follows them, so the shares add up to the whole step.
#pragma once

#include <cuda_runtime.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "solver/backend/cuda/cuda_check.hpp"

namespace scree::cuda {

class PhaseTimer {
 public:
  PhaseTimer() = default;
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;
  ~PhaseTimer() {
    if (!enabled_) return;
    write();
    for (cudaEvent_t event : events_) cudaEventDestroy(event);
  }

  void enable(const std::string& path) {
    path_ = path;
    enabled_ = true;
    events_.resize(kMaximumMarks);
    for (cudaEvent_t& event : events_) SCREE_CUDA_CHECK(cudaEventCreate(&event));
  }

  void begin_step() {
    if (!enabled_) return;
    marks_ = 0;
    SCREE_CUDA_CHECK(cudaEventRecord(events_[marks_++]));
    step_start_ = std::chrono::steady_clock::now();
  }

  void mark(const char* phase) {
    if (!enabled_ || marks_ >= kMaximumMarks) return;
    names_[marks_] = phase;
    SCREE_CUDA_CHECK(cudaEventRecord(events_[marks_++]));
  }

  void end_step() {
    if (!enabled_) return;
    SCREE_CUDA_CHECK(cudaEventSynchronize(events_[marks_ - 1]));
    for (int k = 1; k < marks_; ++k) {
      float milliseconds = 0.0f;
      SCREE_CUDA_CHECK(cudaEventElapsedTime(&milliseconds, events_[k - 1], events_[k]));
      seconds_[names_[k]] += 1e-3 * milliseconds;
    }
    wall_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start_).count();
    ++steps_;
  }

 private:
  void write() const {
    std::FILE* file = std::fopen(path_.c_str(), "w");
    if (!file) return;
    double total = 0.0;
    for (const auto& [name, seconds] : seconds_) total += seconds;
    std::fprintf(file,
                 "# phase seconds share_of_step (CUDA events, %llu steps, %.6f s host wall)\n",
                 static_cast<unsigned long long>(steps_), wall_seconds_);
    for (const auto& [name, seconds] : seconds_) {
      std::fprintf(file, "%s %.6f %.4f\n", name.c_str(), seconds,
                   total > 0 ? seconds / total : 0.0);
    }
    std::fclose(file);
  }

  static constexpr int kMaximumMarks = 16;
  bool enabled_ = false;
  std::string path_;
  std::vector<cudaEvent_t> events_;
  std::string names_[kMaximumMarks];
  int marks_ = 0;
  std::map<std::string, double> seconds_;
  double wall_seconds_ = 0.0;
  unsigned long long steps_ = 0;
  std::chrono::steady_clock::time_point step_start_;
};

}  // namespace scree::cuda
