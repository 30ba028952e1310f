# Debris fields and materials (issue 5): the materials XML and the shipped library, grain-size
# curves, the portable random numbers, mass sampling against the reference curves, placement
# without overlap (checked on the final particles), byte-for-byte reproducibility, and the
# <debris> element through gencase.
scree_add_test(NAME debris_tests LABELS unit
  SOURCES
    materials_xml_tests.cpp
    random_and_curve_tests.cpp
    debris_sampling_tests.cpp
    debris_field_tests.cpp
  LIBRARIES scree_gencase_core)
target_compile_definitions(debris_tests PRIVATE
  SCREE_GENCASE_EXECUTABLE="$<TARGET_FILE:scree-gencase>")
add_dependencies(debris_tests scree-gencase)
