# Tests: Catch2 v2 (Debian package catch2) through ctest, labelled unit / parity / validation.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(scree_catch_main STATIC catch_main.cpp)
target_link_libraries(scree_catch_main PUBLIC Catch2::Catch2)

# scree_add_test(NAME <name> LABELS <labels...> SOURCES <files...> LIBRARIES <targets...> [TIMEOUT s])
# One executable per call, registered with ctest under the given labels.
function(scree_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "LABELS;SOURCES;LIBRARIES" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE scree_catch_main ${ARG_LIBRARIES})
  target_compile_definitions(${ARG_NAME} PRIVATE
    SCREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SCREE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

file(GLOB scree_test_subdirectories LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
# SCREE_TEST_DIRECTORIES (optional): build only these test folders, e.g. "solver;gencase".
set(SCREE_TEST_DIRECTORIES "" CACHE STRING "Test folders to build (empty: all)")
foreach(subdirectory ${scree_test_subdirectories})
  get_filename_component(folder_name ${subdirectory} NAME)
  if(SCREE_TEST_DIRECTORIES AND NOT folder_name IN_LIST SCREE_TEST_DIRECTORIES)
    continue()
  endif()
  if(IS_DIRECTORY ${subdirectory} AND EXISTS ${subdirectory}/CMakeLists.txt)
    add_subdirectory(${subdirectory})
  endif()
endforeach()
