# gencase unit tests: lattice and box counts, parameter resolution, the shipped cases, malformed
# inputs, and the scree-gencase command line end to end; meshes (cube against box, units, void,
# body mass properties, overlaps, bad meshes), the body table, and cases/obstacle_body built and
# run 10 steps through scree-solver; `scree-gencase rock`; the VTK case preview (with postproc).
scree_add_test(NAME gencase_tests LABELS unit
  SOURCES
    box_shape_tests.cpp
    parameter_resolution_tests.cpp
    shipped_case_tests.cpp
    malformed_case_tests.cpp
    command_line_tests.cpp
    mesh_case_tests.cpp
    body_table_tests.cpp
    rock_command_tests.cpp
    case_preview_tests.cpp
    initial_field_tests.cpp
    memory_guard_tests.cpp
  LIBRARIES scree_gencase_core)
target_compile_definitions(gencase_tests PRIVATE
  SCREE_GENCASE_EXECUTABLE="$<TARGET_FILE:scree-gencase>"
  SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>")
add_dependencies(gencase_tests scree-gencase scree-solver)
