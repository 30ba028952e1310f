# tests/fuzz: fuzz targets of every parser the tools expose (docs/reliability.md).
#
# Any build: fuzz_corpus_tests (label unit) replays every file of corpus/<target>/ and
# regressions/<target>/ through the same target functions and checks the inputs that once
# crashed (fuzz_regression_tests.cpp).
# SCREE_FUZZ=ON (clang): one libFuzzer executable per target, fuzz_<target>, run by
# scripts/fuzz.sh (fuzz_targets.txt in the build folder lists them). The root CMakeLists.txt
# instruments everything with ASan, UBSan and libFuzzer's coverage in that build.

set(scree_fuzz_targets case_parameters body_table material_table frame)
set(scree_fuzz_case_parameters_source fuzz_key_value_files.cpp)
set(scree_fuzz_body_table_source fuzz_key_value_files.cpp)
set(scree_fuzz_material_table_source fuzz_key_value_files.cpp)
set(scree_fuzz_frame_source fuzz_frame.cpp)
set(scree_fuzz_libraries scree_io)
foreach(target case_parameters body_table material_table frame)
  set(scree_fuzz_${target}_libraries scree_io)
endforeach()

if(TARGET scree_gencase_core)
  list(APPEND scree_fuzz_targets case_xml)
  set(scree_fuzz_case_xml_source fuzz_case_xml.cpp)
  set(scree_fuzz_case_xml_libraries scree_gencase_core)
  list(APPEND scree_fuzz_targets materials_xml)
  set(scree_fuzz_materials_xml_source fuzz_materials_xml.cpp)
  set(scree_fuzz_materials_xml_libraries scree_gencase_core)
  list(APPEND scree_fuzz_libraries scree_gencase_core)
endif()

# Mesh import (assimp) and checks (CGAL): geometry's library where it is built, else (the fuzz
# build, which leaves geometry/ out to stay small) just the import and repair sources, as two
# libraries: mesh_repair.cpp takes minutes to compile instrumented, so CI builds mesh_import only.
set(scree_fuzz_have_mesh OFF)
if(TARGET scree_geometry)
  set(scree_fuzz_have_mesh ON)
  set(scree_fuzz_mesh_import_libraries scree_geometry)
  set(scree_fuzz_mesh_libraries scree_geometry)
elseif(SCREE_FUZZ)
  find_package(Eigen3 NO_MODULE QUIET)
  find_package(assimp CONFIG QUIET)
  find_package(CGAL CONFIG QUIET)
  if(TARGET Eigen3::Eigen AND TARGET assimp::assimp AND TARGET CGAL::CGAL)
    set(scree_fuzz_have_mesh ON)
    add_library(scree_fuzz_mesh_import STATIC
      ${PROJECT_SOURCE_DIR}/geometry/mesh_import.cpp
      ${PROJECT_SOURCE_DIR}/geometry/placement.cpp)
    target_include_directories(scree_fuzz_mesh_import PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(scree_fuzz_mesh_import PUBLIC Eigen3::Eigen PRIVATE assimp::assimp)
    add_library(scree_fuzz_mesh_repair STATIC
      ${PROJECT_SOURCE_DIR}/geometry/mesh_repair.cpp
      ${PROJECT_SOURCE_DIR}/geometry/mesh_mass_properties.cpp)
    target_link_libraries(scree_fuzz_mesh_repair PUBLIC scree_fuzz_mesh_import PRIVATE CGAL::CGAL)
    target_compile_definitions(scree_fuzz_mesh_repair PRIVATE CGAL_EIGEN3_ENABLED)
    set(scree_fuzz_mesh_import_libraries scree_fuzz_mesh_import)
    set(scree_fuzz_mesh_libraries scree_fuzz_mesh_repair)
  else()
    message(STATUS "Scree: no mesh fuzz targets (assimp, CGAL or Eigen not found)")
  endif()
endif()
# The grain-size CSV reader: geometry's library, or its one source in the fuzz build.
if(TARGET scree_geometry)
  set(scree_fuzz_grain_size_csv_libraries scree_geometry)
elseif(SCREE_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/geometry/grain_size_curve.cpp)
  add_library(scree_fuzz_grain_size_curve STATIC ${PROJECT_SOURCE_DIR}/geometry/grain_size_curve.cpp)
  target_include_directories(scree_fuzz_grain_size_curve PUBLIC ${PROJECT_SOURCE_DIR})
  set(scree_fuzz_grain_size_csv_libraries scree_fuzz_grain_size_curve)
endif()
if(scree_fuzz_grain_size_csv_libraries)
  list(APPEND scree_fuzz_targets grain_size_csv)
  set(scree_fuzz_grain_size_csv_source fuzz_grain_size_csv.cpp)
  list(APPEND scree_fuzz_libraries ${scree_fuzz_grain_size_csv_libraries})
endif()

if(scree_fuzz_have_mesh)
  list(APPEND scree_fuzz_targets mesh_import mesh)
  set(scree_fuzz_mesh_import_source fuzz_mesh_import.cpp)
  set(scree_fuzz_mesh_source fuzz_mesh.cpp)
  list(APPEND scree_fuzz_libraries ${scree_fuzz_mesh_libraries})
endif()

set(scree_fuzz_sources "")
foreach(target ${scree_fuzz_targets})
  list(APPEND scree_fuzz_sources ${scree_fuzz_${target}_source})
endforeach()
list(REMOVE_DUPLICATES scree_fuzz_sources)

if(SCREE_FUZZ)
  foreach(target ${scree_fuzz_targets})
    add_executable(fuzz_${target} libfuzzer_entry.cpp ${scree_fuzz_${target}_source})
    target_compile_definitions(fuzz_${target} PRIVATE SCREE_FUZZ_FUNCTION=fuzz_${target})
    target_link_libraries(fuzz_${target} PRIVATE ${scree_fuzz_${target}_libraries})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  # scree_fuzz_targets: all of them; scree_fuzz_ci_targets: all but fuzz_mesh (CI's short run).
  add_custom_target(scree_fuzz_targets)
  add_custom_target(scree_fuzz_ci_targets)
  foreach(target ${scree_fuzz_targets})
    add_dependencies(scree_fuzz_targets fuzz_${target})
    if(NOT target STREQUAL "mesh")
      add_dependencies(scree_fuzz_ci_targets fuzz_${target})
    endif()
  endforeach()
  string(REPLACE ";" " " scree_fuzz_target_list "${scree_fuzz_targets}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.txt "${scree_fuzz_target_list}\n")
else()
  scree_add_test(NAME fuzz_corpus_tests LABELS unit
    SOURCES fuzz_corpus_tests.cpp fuzz_regression_tests.cpp ${scree_fuzz_sources}
    LIBRARIES ${scree_fuzz_libraries}
    TIMEOUT 300)
  target_compile_definitions(fuzz_corpus_tests PRIVATE
    SCREE_FUZZ_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}"
    $<$<BOOL:${scree_fuzz_have_mesh}>:SCREE_FUZZ_HAVE_MESH=1>
    $<$<BOOL:${scree_fuzz_grain_size_csv_libraries}>:SCREE_FUZZ_HAVE_GRAIN_SIZE_CSV=1>
    $<$<TARGET_EXISTS:scree_gencase_core>:SCREE_FUZZ_HAVE_CASE_XML=1>)
endif()
