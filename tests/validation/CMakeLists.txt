# Validation: end-to-end runs of the shipped cases (scree-gencase then scree-solver) compared
# with published data. Each test states its tolerance next to the comparison.
if(TARGET scree-gencase)
  scree_add_test(NAME dambreak2d_validation LABELS validation
    SOURCES dambreak2d_validation.cpp validation_support.cpp
    LIBRARIES scree_io scree_solver_app TIMEOUT 1200)
  scree_add_test(NAME hydrostatic2d_validation LABELS validation
    SOURCES hydrostatic2d_validation.cpp validation_support.cpp
    LIBRARIES scree_io scree_solver_app TIMEOUT 1200)
  foreach(test_name dambreak2d_validation hydrostatic2d_validation)
    target_compile_definitions(${test_name} PRIVATE
      SCREE_GENCASE_EXECUTABLE="$<TARGET_FILE:scree-gencase>"
      SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>")
    add_dependencies(${test_name} scree-gencase scree-solver)
  endforeach()
endif()
