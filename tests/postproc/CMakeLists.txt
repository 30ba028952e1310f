# postproc tests: VTK output read back with VTK's readers, damaged frames, probes, PIV.
if(TARGET scree_postproc_core)
  scree_add_test(NAME postproc_tests LABELS unit
    SOURCES test_frames.cpp vtk_conversion_tests.cpp probe_tests.cpp piv_tests.cpp
      body_tests.cpp
    LIBRARIES scree_postproc_core)
endif()
