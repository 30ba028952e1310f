# Rigid bodies and DCDEM contacts (dry scenes built in memory, run on the CPU backend).
scree_add_test(NAME body_tests LABELS unit
  SOURCES restitution_tests.cpp substep_tests.cpp periodic_body_tests.cpp dem_scene.cpp
  LIBRARIES scree_solver_app)

# The block on the incline (2 s of sliding and of holding still: 40 s of CPU, 4x that under the
# sanitizers): a validation scene, run with the validation label (the release run of CI), not in
# the sanitizer run of the unit tests.
scree_add_test(NAME body_friction_tests LABELS validation
  SOURCES friction_tests.cpp dem_scene.cpp
  LIBRARIES scree_solver_app)

# Wet scenes: minutes of CPU time, outside the CI labels (ctest -L slow).
scree_add_test(NAME body_buoyancy_tests LABELS slow
  SOURCES buoyancy_tests.cpp dem_scene.cpp
  LIBRARIES scree_solver_app TIMEOUT 3600)

# The cubes_dambreak case end to end (its cubes are STL meshes: needs the geometry library).
if(TARGET scree_geometry)
  scree_add_test(NAME cubes_dambreak_case_tests LABELS unit
    SOURCES cubes_dambreak_case_tests.cpp
    LIBRARIES scree_io TIMEOUT 900)
  target_compile_definitions(cubes_dambreak_case_tests PRIVATE
    SCREE_GENCASE_EXECUTABLE="$<TARGET_FILE:scree-gencase>"
    SCREE_SOLVER_EXECUTABLE="$<TARGET_FILE:scree-solver>")
  add_dependencies(cubes_dambreak_case_tests scree-gencase scree-solver)
endif()

# The DEM validation scenes of scree-validate-dem at their coarsest resolution (its --quick run):
# each headline within its tolerance. validation/dem is normally added from validation/; added
# here when that has not happened yet (its guard keeps one definition).
if(NOT TARGET scree_dem_validation AND EXISTS ${PROJECT_SOURCE_DIR}/validation/dem/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/validation/dem ${CMAKE_CURRENT_BINARY_DIR}/validation-dem)
endif()
if(TARGET scree_dem_validation)
  scree_add_test(NAME dem_validation_tests LABELS unit
    SOURCES ${PROJECT_SOURCE_DIR}/validation/dem/dem_validation_tests.cpp
    LIBRARIES scree_dem_validation TIMEOUT 900)
endif()

# The many-bodies benchmark (bench/bodies) shares this folder's scene builder; built with the
# tests, never run by ctest.
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/bodies/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/bodies ${CMAKE_BINARY_DIR}/bench/bodies)
endif()
