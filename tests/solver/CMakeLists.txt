scree_add_test(NAME solver_unit_tests LABELS unit
  SOURCES kernel_tests.cpp equation_of_state_tests.cpp neighbour_search_tests.cpp
          momentum_conservation_tests.cpp frame_format_tests.cpp case_parameters_tests.cpp
          restart_tests.cpp run_failure_tests.cpp test_particles.cpp
  LIBRARIES scree_solver_app)
