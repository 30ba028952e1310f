# postproc tests: VTK output read back with VTK's readers, damaged frames, probes, PIV, bodies.
if(TARGET scree_postproc_core)
  set(scree_postproc_test_sources
    test_frames.cpp vtk_conversion_tests.cpp probe_tests.cpp piv_tests.cpp body_tests.cpp
    piv_interframe_tests.cpp)
  set(scree_postproc_test_libraries scree_postproc_core)
  # The body surfaces test writes its input with gencase's writer (needs geometry's mesh type).
  if(TARGET scree_geometry AND TARGET scree_gencase_core)
    list(APPEND scree_postproc_test_sources body_surface_tests.cpp)
    list(APPEND scree_postproc_test_libraries scree_gencase_core)
  endif()
  scree_add_test(NAME postproc_tests LABELS unit
    SOURCES ${scree_postproc_test_sources}
    LIBRARIES ${scree_postproc_test_libraries})
endif()
