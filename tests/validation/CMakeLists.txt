# Validation: the quick subset of `scree validate` (validation/validate.py --quick): every case's
# coarse resolutions end to end (scree-gencase, scree-solver, scree-measure) against published
# data, with the tolerances of cases/<name>/validation.json; fails when a case leaves them.
# dambreak2d_validation.cpp and hydrostatic2d_validation.cpp are the harness tests/gpu compiles
# into gpu_validation_tests (the same cases with --backend gpu, for GPU machines without python).
if(TARGET scree_validation)
  scree_add_test(NAME measure_tests LABELS unit SOURCES measure_tests.cpp fluid_test_measure_tests.cpp
    LIBRARIES scree_validation)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(TARGET scree-gencase AND TARGET scree-measure AND Python3_Interpreter_FOUND)
  add_test(NAME validation_quick
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/validate.py --quick
            --build ${PROJECT_BINARY_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/quick)
  set_tests_properties(validation_quick PROPERTIES LABELS validation TIMEOUT 1800)
endif()
# validation/report.py on made-up records (skipped without matplotlib), with an interpreter that
# has matplotlib: the one found, else Debian's own (python3-matplotlib, scripts/install-deps.sh),
# which a python3 earlier on PATH (pyenv, a virtual environment) may hide.
if(Python3_Interpreter_FOUND)
  set(scree_report_python ${Python3_EXECUTABLE})
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import matplotlib" RESULT_VARIABLE scree_no_matplotlib
                  OUTPUT_QUIET ERROR_QUIET)
  if(scree_no_matplotlib AND EXISTS /usr/bin/python3)
    execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE scree_no_matplotlib
                    OUTPUT_QUIET ERROR_QUIET)
    if(NOT scree_no_matplotlib)
      set(scree_report_python /usr/bin/python3)
    endif()
  endif()
  add_test(NAME report_tests COMMAND ${scree_report_python} ${CMAKE_CURRENT_SOURCE_DIR}/report_tests.py)
  set_tests_properties(report_tests PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)
  # validate.py's self-convergence error when a case runs in parts (--resolutions).
  add_test(NAME self_convergence_tests
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/self_convergence_tests.py)
  set_tests_properties(self_convergence_tests PROPERTIES LABELS unit TIMEOUT 60)
endif()
