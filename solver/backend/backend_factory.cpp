#include "solver/backend/backend_factory.hpp"

#include <stdexcept>

#if defined(SCREE_HAVE_CUDA)
#include "solver/backend/cuda/cuda_backend.hpp"
#endif

namespace scree {

bool gpu_backend_available() {
#if defined(SCREE_HAVE_CUDA)
  return cuda_device_count() > 0;
#else
  return false;
#endif
}

std::unique_ptr<Backend> make_backend(const std::string& name, const SolverSettings& settings) {
  if (name == "auto") return make_backend(gpu_backend_available() ? "gpu" : "cpu", settings);
  if (name == "cpu") return make_openmp_backend(settings);
  if (name == "gpu") {
#if defined(SCREE_HAVE_CUDA)
    return make_cuda_backend(settings);
#else
    throw std::runtime_error(
        "this scree-solver was built without CUDA; use --backend cpu or "
        "rebuild with nvcc installed");
#endif
  }
  throw std::invalid_argument("unknown backend '" + name + "' (cpu or gpu)");
}

}  // namespace scree
