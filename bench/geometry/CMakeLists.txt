# Voxelization benchmark: built with the project, never run by ctest.
if(TARGET scree_geometry)
  add_executable(voxelize_benchmark voxelize_benchmark.cpp)
  target_link_libraries(voxelize_benchmark PRIVATE scree_geometry)
endif()
