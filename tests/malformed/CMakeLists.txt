# tests/malformed: the malformed-input suite (expectations.txt, inputs/; docs/reliability.md).
# Runs the real tools, so it needs all three.
if(TARGET scree-gencase AND TARGET scree-solver AND TARGET scree-postproc)
  scree_add_test(NAME malformed_input_tests LABELS unit
    SOURCES malformed_input_tests.cpp tool_run.cpp
    LIBRARIES scree_io
    TIMEOUT 600)
  target_compile_definitions(malformed_input_tests PRIVATE
    SCREE_MALFORMED_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}"
    SCREE_GENCASE_EXECUTABLE="$<TARGET_FILE:scree-gencase>"
    SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>"
    SCREE_POSTPROC_EXECUTABLE="$<TARGET_FILE:scree-postproc>")
  add_dependencies(malformed_input_tests scree-gencase scree-solver scree-postproc)
else()
  message(STATUS "Scree: no malformed-input suite (it needs scree-gencase, scree-solver and "
                 "scree-postproc)")
endif()
