# scree-validate-dem: the DEM validation scenes (restitution, Hertz contact time, incline, oblique
# impact, buoyancy) and the DEM stability map, built in memory with the dem_scene builder of
# tests/bodies and run on the CPU backend; writes the result records of validation/README.md.
# Added from validation/CMakeLists.txt, or from tests/bodies when that comes first (the guard
# keeps one definition).
if(TARGET scree_dem_validation)
  return()
endif()

add_library(scree_dem_validation STATIC
  dem_records.cpp
  dem_impacts.cpp
  dem_incline.cpp
  dem_oblique.cpp
  dem_buoyancy.cpp
  dem_stability.cpp
  dem_validation.cpp
  ${PROJECT_SOURCE_DIR}/tests/bodies/dem_scene.cpp)
target_include_directories(scree_dem_validation PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/bodies)
target_link_libraries(scree_dem_validation PUBLIC scree_solver_app)

add_executable(scree-validate-dem dem_validation_main.cpp)
target_link_libraries(scree-validate-dem PRIVATE scree_dem_validation)
