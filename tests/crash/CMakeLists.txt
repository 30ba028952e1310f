# tests/crash: SIGKILL at random moments, frames checked, --restart bit-identical
# (docs/reliability.md). Runs the scree-solver executable.
scree_add_test(NAME crash_restart_tests LABELS unit
  SOURCES sigkill_restart_tests.cpp ${PROJECT_SOURCE_DIR}/tests/solver/test_particles.cpp
  LIBRARIES scree_solver_app
  TIMEOUT 300)
target_include_directories(crash_restart_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_compile_definitions(crash_restart_tests PRIVATE
  SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>")
add_dependencies(crash_restart_tests scree-solver)
