# validation/: scree-measure (the validation measures, on the frame reader and postproc's
# VTK-free sampling only, so it builds wherever the solver builds) and the DEM scene program.
add_library(scree_validation STATIC
  measure_request.cpp
  measure_result_json.cpp
  measure_registry.cpp
  frame_walk.cpp
  measures/dambreak2d_front.cpp
  measures/hydrostatic_tank.cpp
  measures/spheric_probes.cpp
  measures/body_trajectories.cpp
  measures/plane_particles.cpp
  measures/taylor_green_energy.cpp
  measures/rotating_patch_shape.cpp
  measures/mechanical_energy.cpp)
target_include_directories(scree_validation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scree_validation PUBLIC scree_postproc_sampling scree_io scree_physics)
target_compile_options(scree_validation PRIVATE -Wall -Wextra)

add_executable(scree-measure measure_main.cpp)
target_link_libraries(scree-measure PRIVATE scree_validation)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dem/CMakeLists.txt)
  add_subdirectory(dem)
endif()
