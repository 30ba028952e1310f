# Domain decomposition over MPI ranks (docs/distributed.md).
scree_add_test(NAME slab_decomposition_tests LABELS unit
  SOURCES slab_decomposition_tests.cpp
  LIBRARIES scree_distributed)

# The same dam break with bodies on 1, 2 and 3 CPU ranks (mpirun --oversubscribe): needs MPI
# and, for the STL cubes, the geometry library.
if(MPI_CXX_FOUND AND TARGET scree_geometry)
  scree_add_test(NAME rank_count_tests LABELS unit
    SOURCES rank_count_tests.cpp
    LIBRARIES scree_solver_app TIMEOUT 900)
  target_compile_definitions(rank_count_tests PRIVATE
    SCREE_GENCASE_EXECUTABLE="$<TARGET_FILE:scree-gencase>"
    SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>"
    SCREE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(rank_count_tests scree-gencase scree-solver)
endif()

# MpiRankExchange itself on three ranks.
if(MPI_CXX_FOUND)
  add_executable(mpi_exchange_tests mpi_exchange_tests.cpp)
  target_link_libraries(mpi_exchange_tests PRIVATE scree_distributed Catch2::Catch2)
  add_test(NAME mpi_exchange_tests COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3
    --oversubscribe ${MPIEXEC_PREFLAGS} $<TARGET_FILE:mpi_exchange_tests>)
  set(mpi_test_environment "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if(SCREE_SANITIZE)
    # Open MPI's plugins, unloaded at MPI_Finalize, leave allocations LeakSanitizer can neither
    # attribute nor suppress by library (open-mpi/ompi#12584); addresses and undefined behaviour
    # are still checked.
    list(APPEND mpi_test_environment
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1")
  endif()
  set_tests_properties(mpi_exchange_tests PROPERTIES LABELS unit TIMEOUT 120
    ENVIRONMENT "${mpi_test_environment}")
endif()
