# solver/: physics (header-only INTERFACE), io (case and frame formats), CPU backend, CUDA backend, app.

# The physics: header-only HOSTDEVICE functions, no dependencies at all.
add_library(scree_physics INTERFACE)
target_include_directories(scree_physics INTERFACE ${PROJECT_SOURCE_DIR})

# Case and frame formats: no CUDA, OpenMP or heavy libraries (linked by gencase, solver, postproc).
find_package(ZLIB REQUIRED)
add_library(scree_io STATIC
  io/atomic_file.cpp
  io/frame.cpp
  io/frame_range.cpp
  io/frame_parts.cpp
  io/key_value_text.cpp
  io/case_parameters.cpp
  io/case_directory.cpp
  io/body_table.cpp
  io/material_table.cpp)
target_include_directories(scree_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scree_io PUBLIC ZLIB::ZLIB)

# Rigid bodies on the host: body table, materials and contact pairs, wall normals, restitution
# calibration (no CUDA, no heavy libraries).
add_library(scree_bodies STATIC
  bodies/body_system.cpp
  bodies/restitution_damping.cpp
  bodies/wall_normals.cpp)
target_link_libraries(scree_bodies PUBLIC scree_physics scree_io OpenMP::OpenMP_CXX)

# Neighbour search helpers and the CPU (OpenMP) backend.
add_library(scree_cpu_backend STATIC
  neighbors/counting_sort.cpp
  backend/solver_settings.cpp
  backend/openmp/openmp_backend.cpp
  backend/openmp/candidate_filter.cpp
  backend/openmp/openmp_rigid_bodies.cpp)
target_link_libraries(scree_cpu_backend PUBLIC scree_physics scree_io scree_bodies OpenMP::OpenMP_CXX)
# AVX2 (x86-64-v3); no contraction (CPU and GPU round alike with SCREE_CUDA_FMAD=OFF). The pair
# loop of the interaction pass (backend/openmp/candidate_filter.hpp) vectorises only with
# -fno-math-errno (sqrtf inline), -fno-trapping-math (its conditional terms become selects) and
# loop unswitching allowed on a large body (the model's and particle a's branches leave the
# loop); none of these changes a result.
target_compile_options(scree_cpu_backend PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-O3 -march=x86-64-v3
  -ffp-contract=off -fno-math-errno -fno-trapping-math --param=max-unswitch-insns=2000
  --param=max-unswitch-level=5>)

# Domain decomposition over MPI ranks (docs/distributed.md): the slab logic always, the exchange
# where MPI is found (Open MPI from Debian; the GPU machine builds without it).
add_library(scree_distributed STATIC distributed/slab_decomposition.cpp distributed/process_ranks.cpp)
target_link_libraries(scree_distributed PUBLIC scree_physics)
if(MPI_CXX_FOUND)
  target_sources(scree_distributed PRIVATE distributed/mpi_rank_exchange.cpp)
  target_link_libraries(scree_distributed PUBLIC MPI::MPI_CXX)
  target_compile_definitions(scree_distributed PUBLIC SCREE_HAVE_MPI=1)
endif()

# The solver application (time loop, frames, run.json) as a library for tests, plus the binary.
add_library(scree_solver_app STATIC
  app/run_options.cpp
  app/run_summary.cpp
  app/state_frames.cpp
  app/body_pose_log.cpp
  app/disk_space_check.cpp
  app/simulation_run.cpp
  backend/backend_factory.cpp)
target_link_libraries(scree_solver_app PUBLIC scree_cpu_backend scree_distributed)
if(SCREE_HAVE_CUDA AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/backend/cuda/CMakeLists.txt)
  add_subdirectory(backend/cuda)
  target_link_libraries(scree_solver_app PUBLIC scree_cuda_backend)
  target_compile_definitions(scree_solver_app PUBLIC SCREE_HAVE_CUDA=1)
endif()

add_executable(scree-solver app/main.cpp)
target_link_libraries(scree-solver PRIVATE scree_solver_app)
