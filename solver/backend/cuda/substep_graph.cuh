// A chain of small launches recorded once as a CUDA graph and replayed: the DEM sub-steps of
// CudaBackend::advance_with_bodies, nine launches each over a few thousand body particles, where
// the launches and the gaps between them, not the kernels, set the cost.
//
// record_and_replay(launches, times): `launches(stream)` issues the launches into `stream`,
// which is being captured (cudaStreamBeginCapture, thread-local mode), so they are recorded, not
// run; the graph is then replayed `times` times on the same stream. The executable graph is kept
// and updated from the next recording (cudaGraphExecUpdate, which succeeds while the launches
// keep their shape and only their arguments change, e.g. the sub-step's dt), else instantiated
// again. The stream is a blocking one: its replays follow what the legacy default stream was
// given before, and what it is given after follows them. No call may touch the legacy stream
// while the capture is open (it would invalidate it); an error inside `launches` ends the capture
// before it propagates.
#pragma once

#include <cuda_runtime.h>

#include "solver/backend/cuda/cuda_check.hpp"

namespace scree::cuda {

class SubstepGraph {
 public:
  SubstepGraph() = default;
  SubstepGraph(const SubstepGraph&) = delete;
  SubstepGraph& operator=(const SubstepGraph&) = delete;
  ~SubstepGraph() {
    if (executable_) cudaGraphExecDestroy(executable_);
    if (stream_) cudaStreamDestroy(stream_);
  }

  template <class Launches>
  void record_and_replay(Launches&& launches, int times) {
    if (!stream_) SCREE_CUDA_CHECK(cudaStreamCreateWithFlags(&stream_, cudaStreamDefault));
    SCREE_CUDA_CHECK(cudaStreamBeginCapture(stream_, cudaStreamCaptureModeThreadLocal));
    try {
      launches(stream_);
    } catch (...) {
      cudaGraph_t abandoned = nullptr;
      cudaStreamEndCapture(stream_, &abandoned);
      if (abandoned) cudaGraphDestroy(abandoned);
      throw;
    }
    cudaGraph_t graph = nullptr;
    SCREE_CUDA_CHECK(cudaStreamEndCapture(stream_, &graph));
    if (executable_) {
      cudaGraphExecUpdateResultInfo result{};
      if (cudaGraphExecUpdate(executable_, graph, &result) != cudaSuccess) {
        cudaGetLastError();  // the failed update is not an error of the run: instantiate anew
        SCREE_CUDA_CHECK(cudaGraphExecDestroy(executable_));
        executable_ = nullptr;
      }
    }
    if (!executable_) {
      const cudaError_t instantiated = cudaGraphInstantiate(&executable_, graph, 0);
      cudaGraphDestroy(graph);
      SCREE_CUDA_CHECK(instantiated);
    } else {
      SCREE_CUDA_CHECK(cudaGraphDestroy(graph));
    }
    for (int k = 0; k < times; ++k) SCREE_CUDA_CHECK(cudaGraphLaunch(executable_, stream_));
  }

 private:
  cudaStream_t stream_ = nullptr;
  cudaGraphExec_t executable_ = nullptr;
};

}  // namespace scree::cuda
