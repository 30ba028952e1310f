# tests/crash: crash and resource safety. SIGKILL at random moments, frames checked, --restart
# bit-identical; the disk space check
# (docs/reliability.md). Both run the scree-solver executable.
scree_add_test(NAME crash_restart_tests LABELS unit
  SOURCES sigkill_restart_tests.cpp ${PROJECT_SOURCE_DIR}/tests/solver/test_particles.cpp
  LIBRARIES scree_solver_app
  TIMEOUT 300)
target_include_directories(crash_restart_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_compile_definitions(crash_restart_tests PRIVATE
  SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>")
add_dependencies(crash_restart_tests scree-solver)

# Resources: the disk space check (solver/app/disk_space_check.hpp), unit and end to end.
scree_add_test(NAME disk_space_tests LABELS unit
  SOURCES disk_space_tests.cpp ${PROJECT_SOURCE_DIR}/tests/solver/test_particles.cpp
  LIBRARIES scree_solver_app
  TIMEOUT 120)
target_include_directories(disk_space_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_compile_definitions(disk_space_tests PRIVATE
  SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>")
add_dependencies(disk_space_tests scree-solver)
