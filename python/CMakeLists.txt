# python/bendcap: the reader of runs and reports and the plots; its tests read outputs that the
# project's binaries make in the test itself (python/tests/test_bendcap.py).
if(BENDCAP_BUILD_TESTS)
  add_test(NAME Python.ReaderAndPlots
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_bendcap.py)
  set_tests_properties(Python.ReaderAndPlots PROPERTIES LABELS unit
                       ENVIRONMENT "BENDCAP_BIN=$<TARGET_FILE_DIR:bendcap-axisym>;BENDCAP_SOURCE=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
endif()
