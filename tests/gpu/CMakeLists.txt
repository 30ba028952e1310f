# GPU tests (label parity): CPU/GPU backend parity and out-of-memory handling. Built whenever the
# CUDA backend is (CI compiles them with nvcc and no GPU: each test then prints "skipped: no GPU"
# and passes); they run on the device machines through bench/gpu/run.sh.
if(TARGET scree_cuda_backend)
  set(scree_gpu_test_support gpu_test_support.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../solver/test_particles.cpp)
  scree_add_test(NAME gpu_parity_tests LABELS parity
    SOURCES gpu_parity_tests.cpp ${scree_gpu_test_support}
    LIBRARIES scree_solver_app TIMEOUT 900)
  scree_add_test(NAME gpu_memory_tests LABELS parity
    SOURCES gpu_memory_tests.cpp ${scree_gpu_test_support}
    LIBRARIES scree_solver_app)
  # Rigid bodies and DCDEM contacts: scenes built in memory with tests/bodies/dem_scene.cpp.
  scree_add_test(NAME gpu_body_parity_tests LABELS parity
    SOURCES gpu_body_parity_tests.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../bodies/dem_scene.cpp
            ${scree_gpu_test_support}
    LIBRARIES scree_solver_app TIMEOUT 900)
  # The CUDA backend on several ranks, through an MPI launcher (skips without one).
  scree_add_test(NAME gpu_rank_tests LABELS parity
    SOURCES gpu_rank_tests.cpp ${scree_gpu_test_support}
    LIBRARIES scree_solver_app TIMEOUT 900)
  target_compile_definitions(gpu_rank_tests PRIVATE
    SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>")
  add_dependencies(gpu_rank_tests scree-solver)
  # With gencase in the build the parity test builds its cases from cases/*/case.xml in memory;
  # without it (SCREE_SOLVER_ONLY) it reads case directories from $SCREE_GPU_CASES.
  if(TARGET scree_gencase_core)
    foreach(test_name gpu_parity_tests gpu_memory_tests)
      target_link_libraries(${test_name} PRIVATE scree_gencase_core)
      target_compile_definitions(${test_name} PRIVATE SCREE_GPU_TESTS_WITH_GENCASE=1)
    endforeach()
  endif()
endif()

# The validation tests of tests/validation, unchanged, with scree-solver --backend gpu: their
# path macros become the functions of gpu_validation_paths.hpp (force-included), and a main of
# our own skips without a GPU.
set(scree_validation_folder ${CMAKE_CURRENT_SOURCE_DIR}/../validation)
if(TARGET scree_cuda_backend AND EXISTS ${scree_validation_folder}/validation_support.cpp)
  add_executable(gpu_validation_tests gpu_validation_main.cpp
    ${scree_validation_folder}/dambreak2d_validation.cpp
    ${scree_validation_folder}/hydrostatic2d_validation.cpp
    ${scree_validation_folder}/validation_support.cpp)
  target_include_directories(gpu_validation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(gpu_validation_tests PRIVATE Catch2::Catch2 scree_io scree_solver_app)
  if(TARGET scree-gencase)
    set(scree_gpu_validation_gencase $<TARGET_FILE:scree-gencase>)
  else()
    set(scree_gpu_validation_gencase scree-gencase)
  endif()
  target_compile_definitions(gpu_validation_tests PRIVATE
    SCREE_BUILD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SCREE_BUILD_GENCASE="${scree_gpu_validation_gencase}"
    SCREE_BUILD_SOLVER="$<TARGET_FILE:scree-solver>"
    SCREE_SOURCE_DIR=scree::gpu_testing::validation_source_directory\(\)
    SCREE_GENCASE_EXECUTABLE=scree::gpu_testing::validation_gencase_command\(\)
    SCREE_SOLVER_EXECUTABLE=scree::gpu_testing::validation_solver_command\(\))
  target_compile_options(gpu_validation_tests PRIVATE
    -include ${CMAKE_CURRENT_SOURCE_DIR}/gpu_validation_paths.hpp)
  add_dependencies(gpu_validation_tests scree-solver)
  add_test(NAME gpu_validation_tests COMMAND gpu_validation_tests)
  set_tests_properties(gpu_validation_tests PROPERTIES LABELS "parity;validation" TIMEOUT 1200
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
