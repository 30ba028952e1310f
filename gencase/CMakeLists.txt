# gencase/: the case XML to case directory tool.
#   scree_gencase_core  case XML -> CaseDescription -> CaseData (testable, no I/O but reading XML)
#   scree-gencase       the command line (writes the case directory, dispatches `check`
#                       and `rock`)

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(TINYXML2 QUIET IMPORTED_TARGET tinyxml2)
endif()
if(TARGET PkgConfig::TINYXML2)
  set(scree_tinyxml2 PkgConfig::TINYXML2)
else()
  find_library(scree_tinyxml2 tinyxml2)
  if(NOT scree_tinyxml2)
    message(FATAL_ERROR "gencase needs TinyXML2 (Debian: apt-get install libtinyxml2-dev)")
  endif()
endif()

# muParser evaluates the initial velocity and pressure expressions (initial_fields.hpp).
if(PkgConfig_FOUND)
  pkg_check_modules(MUPARSER QUIET IMPORTED_TARGET muparser)
endif()
if(NOT TARGET PkgConfig::MUPARSER)
  message(FATAL_ERROR "gencase needs muParser (Debian: apt-get install libmuparser-dev)")
endif()

add_library(scree_gencase_core STATIC
  xml_attributes.cpp
  materials_xml.cpp
  debris_xml.cpp
  case_xml_reader.cpp
  initial_fields.cpp
  lattice.cpp
  lattice_shell.cpp
  box_shapes.cpp
  parameter_resolution.cpp
  case_builder.cpp
  memory_guard.cpp
  case_summary.cpp
  debris_report.cpp)
target_include_directories(scree_gencase_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scree_gencase_core PUBLIC scree_io scree_physics PRIVATE ${scree_tinyxml2} PkgConfig::MUPARSER)
# The shipped materials library (materials/materials.xml of the source tree), used by a case
# whose <materials> element names no file of its own (gencase/materials_xml.hpp).
target_compile_definitions(scree_gencase_core PRIVATE
  SCREE_MATERIALS_LIBRARY="${PROJECT_SOURCE_DIR}/materials/materials.xml")

add_executable(scree-gencase main.cpp)
target_link_libraries(scree-gencase PRIVATE scree_gencase_core)

# Mesh support (and `scree-gencase check`) only when geometry/ is part of the build.
if(TARGET scree_geometry)
  # PUBLIC: the executable and the tests see it too.
  target_compile_definitions(scree_gencase_core PUBLIC SCREE_GENCASE_HAVE_GEOMETRY=1)
  target_link_libraries(scree_gencase_core PUBLIC scree_geometry)
  target_sources(scree_gencase_core PRIVATE mesh_shapes.cpp rock_command.cpp debris_field.cpp)
  message(STATUS "Scree: gencase with geometry (meshes, check)")
else()
  message(STATUS "Scree: gencase without geometry (boxes only; `check` unavailable)")
endif()

# The case preview (<case>/preview.vtp) only when postproc/ (VTK) is part of the build; the root
# CMakeLists.txt adds postproc before gencase.
if(TARGET scree_postproc_core)
  target_compile_definitions(scree_gencase_core PUBLIC SCREE_GENCASE_HAVE_POSTPROC=1)
  target_link_libraries(scree_gencase_core PUBLIC scree_postproc_core)
  target_sources(scree_gencase_core PRIVATE case_preview.cpp)
  # <case>/body_surfaces.vtp needs the mesh type of geometry/ as well as VTK.
  if(TARGET scree_geometry)
    target_sources(scree_gencase_core PRIVATE body_surfaces.cpp)
  endif()
  message(STATUS "Scree: gencase with the VTK case preview")
else()
  message(STATUS "Scree: gencase without postproc (no preview.vtp)")
endif()
