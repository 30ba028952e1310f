# postproc/: frames to ParaView files, probe time series, PIV-like fields and plots (VTK 9).
# The sampling part (frames, kernel interpolation, probes, reference records) needs no VTK: it
# also builds in solver-only trees, where scree-measure (validation/) uses it.
add_library(scree_postproc_sampling STATIC
  command_line.cpp
  frame_series.cpp
  particle_view.cpp
  particle_filter.cpp
  particle_grid.cpp
  kernel_sampler.cpp
  probe_definitions.cpp
  reference_record.cpp
  probe_sampling.cpp
  probe_series.cpp
  probe_comparison.cpp
  body_poses.cpp)
target_include_directories(scree_postproc_sampling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scree_postproc_sampling PUBLIC scree_io scree_physics)
target_compile_options(scree_postproc_sampling PRIVATE -Wall -Wextra)

if(NOT SCREE_WITH_POSTPROC)
  return()
endif()

find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

add_library(scree_postproc_core STATIC
  pvd_collection.cpp
  vtk_particles.cpp
  vtk_xml_output.cpp
  vtk_conversion.cpp
  vtk_command.cpp
  gnuplot_plot.cpp
  probe_plot.cpp
  probe_command.cpp
  piv_field.cpp
  piv_files.cpp
  piv_comparison.cpp
  piv_time_average.cpp
  piv_command.cpp
  body_poses.cpp
  body_trajectory.cpp
  body_plot.cpp
  bodies_command.cpp
  body_surface_frames.cpp)
target_include_directories(scree_postproc_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scree_postproc_core PUBLIC scree_postproc_sampling scree_io scree_physics ${VTK_LIBRARIES})
target_compile_options(scree_postproc_core PRIVATE -Wall -Wextra)

add_executable(scree-postproc main.cpp)
target_link_libraries(scree-postproc PRIVATE scree_postproc_core)
vtk_module_autoinit(TARGETS scree-postproc scree_postproc_core MODULES ${VTK_LIBRARIES})
