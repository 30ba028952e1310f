scree_add_test(NAME solver_unit_tests LABELS unit
  SOURCES kernel_tests.cpp equation_of_state_tests.cpp neighbour_search_tests.cpp
          momentum_conservation_tests.cpp frame_format_tests.cpp case_parameters_tests.cpp
          restart_tests.cpp run_failure_tests.cpp material_table_tests.cpp shifting_tests.cpp
          tensile_correction_tests.cpp candidate_filter_tests.cpp
          contact_candidates_tests.cpp frame_parts_tests.cpp frame_range_tests.cpp
          solid_gather_tests.cpp
          test_particles.cpp
  LIBRARIES scree_solver_app)

# Signals: runs the scree-solver executable and stops it.
scree_add_test(NAME solver_signal_tests LABELS unit
  SOURCES signal_stop_tests.cpp test_particles.cpp
  LIBRARIES scree_solver_app)
target_compile_definitions(solver_signal_tests PRIVATE
  SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>")
add_dependencies(solver_signal_tests scree-solver)
