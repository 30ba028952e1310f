# geometry/: mesh import (assimp), checks and repair (CGAL), voxelization to the global particle
# lattice (OpenVDB) and mass properties. Knows nothing of SPH.
#
# Heavy headers are confined: CGAL only in mesh_repair.cpp and mesh_slice.cpp, OpenVDB only in
# voxelize.cpp, assimp only in mesh_import.cpp. Public headers expose std and Eigen types only.

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED CONFIG)
find_package(CGAL REQUIRED CONFIG)
# Debian installs OpenVDB's find module outside CMake's default module path; it needs
# Boost.Iostreams (libboost-iostreams-dev) and TBB.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)

add_library(scree_geometry STATIC
  placement.cpp
  primitive_meshes.cpp
  procedural_rock.cpp
  mesh_import.cpp
  mesh_export.cpp
  mesh_repair.cpp
  mesh_slice.cpp
  mesh_section.cpp
  mesh_mass_properties.cpp
  mesh_curvature.cpp
  voxelize.cpp
  lattice_mass_properties.cpp
  moment_matching.cpp
  check_report.cpp
  # Debris fields (issue 5): no CGAL/OpenVDB/assimp headers in these.
  grain_size_curve.cpp
  debris_shapes.cpp
  debris_sampling.cpp
  debris_rasterize.cpp
  debris_placement.cpp)
target_include_directories(scree_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scree_geometry
  PUBLIC Eigen3::Eigen
  PRIVATE assimp::assimp CGAL::CGAL OpenVDB::openvdb)
# Hole fairing (triangulate_refine_and_fair_hole) needs CGAL's Eigen sparse solver.
target_compile_definitions(scree_geometry PRIVATE CGAL_EIGEN3_ENABLED)

# The benchmark lives in bench/geometry; the root CMakeLists.txt does not descend into bench/,
# so it is added from here (built, never run by ctest).
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/geometry/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/geometry ${CMAKE_BINARY_DIR}/bench/geometry)
endif()
