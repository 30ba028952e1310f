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
  # With gencase in the build the parity test builds its cases from cases/*/case.xml in memory;
  # without it (SCREE_SOLVER_ONLY) it reads case directories from $SCREE_GPU_CASES.
  if(TARGET scree_gencase_core)
    foreach(test_name gpu_parity_tests gpu_memory_tests)
      target_link_libraries(${test_name} PRIVATE scree_gencase_core)
      target_compile_definitions(${test_name} PRIVATE SCREE_GPU_TESTS_WITH_GENCASE=1)
    endforeach()
  endif()
endif()
