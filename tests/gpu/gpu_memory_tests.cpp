// Out of GPU memory: asking for far more particles than the card holds gives a clear error with
// the particle count that would fit, before anything is allocated; the backend stays usable.
#include <catch2/catch.hpp>
#include <iostream>
#include <string>

#include "../solver/test_particles.hpp"
#include "gpu_test_support.hpp"
#include "solver/backend/cuda/cuda_backend.hpp"

using namespace scree;

TEST_CASE("GPU out of memory: a clear message with the count that fits", "[gpu][memory]") {
  if (gpu_testing::skip_without_gpu("GPU out of memory")) return;
  const io::CaseParameters parameters = testing::box_parameters(3, 0.1, 0.005, false);
  const SolverSettings settings = make_solver_settings(parameters);
  const std::size_t far_too_many = std::size_t{1} << 40;  // 1.1e12 particles: > 100 TB
  std::size_t fit = 0;
  try {
    plan_cuda_memory(far_too_many, settings);
    FAIL("plan_cuda_memory accepted 2^40 particles");
  } catch (const CudaOutOfMemoryError& error) {
    const std::string message = error.what();
    std::cout << "out-of-memory message: " << message << std::endl;
    CHECK(message.find("GPU out of memory") != std::string::npos);
    CHECK(message.find(std::to_string(far_too_many) + " particles") != std::string::npos);
    CHECK(message.find("at most " + std::to_string(error.particles_that_fit()) +
                       " particles fit") != std::string::npos);
    fit = error.particles_that_fit();
  }
  REQUIRE(fit > 1000000);  // any card of today holds a million particles
  REQUIRE(fit < far_too_many);
  // The suggested count passes the same check; one particle per 8 more does not.
  const CudaMemoryPlan plan = plan_cuda_memory(fit, settings);
  CHECK(plan.total_bytes <= plan.free_bytes);
  CHECK_THROWS_AS(plan_cuda_memory(fit + fit / 8 + 1, settings), CudaOutOfMemoryError);

  // No sticky error: the backend still loads and steps a small case.
  auto backend = make_cuda_backend(settings);
  const ParticleState state = testing::lattice_fluid(parameters, 0.01, 3);
  backend->load(state);
  const StepReport report = backend->step(0.0, 0);
  CHECK(report.time_step > 0);
  CHECK(backend->particle_count() == state.size());
  CHECK(backend->bytes_per_particle() < 120.0);
}
