# Debris fields and materials (issue 5): the materials XML and the shipped library, grain-size
# curves, the portable random numbers, mass sampling against the reference curves, placement
# without overlap (checked on the final particles), byte-for-byte reproducibility, and the
# <debris> element through gencase. The debris parts need the geometry library.
set(scree_debris_test_sources materials_xml_tests.cpp)
if(TARGET scree_geometry)
  list(APPEND scree_debris_test_sources
    random_and_curve_tests.cpp
    debris_sampling_tests.cpp
    debris_field_tests.cpp
    debris_shell_tests.cpp)
endif()
scree_add_test(NAME debris_tests LABELS unit
  SOURCES ${scree_debris_test_sources}
  LIBRARIES scree_gencase_core)
target_compile_definitions(debris_tests PRIVATE
  SCREE_GENCASE_EXECUTABLE="$<TARGET_FILE:scree-gencase>")
add_dependencies(debris_tests scree-gencase)
