# Tests of geometry/ (import, repair, voxelization, mass properties). The scan tests read
# ${SCREE_SHARED_DIR}/data/scans and skip with a warning when it is absent.
if(TARGET scree_geometry)
  scree_add_test(NAME geometry_tests LABELS unit TIMEOUT 300
    SOURCES
      test_mass_properties.cpp
      test_mesh_curvature.cpp
      test_mesh_import.cpp
      test_mesh_repair.cpp
      test_voxelize.cpp
      test_mesh_section.cpp
      test_scans.cpp
      test_check_report.cpp
      test_procedural_rock.cpp
    LIBRARIES scree_geometry)
endif()
