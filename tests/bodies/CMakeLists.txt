# Rigid bodies and DCDEM contacts (dry scenes built in memory, run on the CPU backend).
scree_add_test(NAME body_tests LABELS unit
  SOURCES restitution_tests.cpp friction_tests.cpp substep_tests.cpp dem_scene.cpp
  LIBRARIES scree_solver_app)
