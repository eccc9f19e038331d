# bendcap::threed — the 3D boundary-element solver on six-node curved triangles, and bendcap-3d.
file(GLOB BENDCAP_THREED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER BENDCAP_THREED_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
if(NOT BENDCAP_THREED_SOURCES)
  return()  # the 3D solver is being written
endif()
add_library(bendcap_threed STATIC ${BENDCAP_THREED_SOURCES})
add_library(bendcap::threed ALIAS bendcap_threed)
target_link_libraries(bendcap_threed PUBLIC bendcap::common PRIVATE bendcap::warnings)
if(OpenMP_CXX_FOUND)
  target_link_libraries(bendcap_threed PUBLIC OpenMP::OpenMP_CXX)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(bendcap-3d main.cpp)
  target_link_libraries(bendcap-3d PRIVATE bendcap::threed bendcap::warnings)
endif()

if(BENDCAP_BUILD_TESTS)
  file(GLOB BENDCAP_THREED_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  if(BENDCAP_THREED_TESTS)
    add_executable(bendcap_threed_tests ${BENDCAP_THREED_TESTS})
    target_link_libraries(bendcap_threed_tests PRIVATE bendcap::threed bendcap::warnings GTest::gtest_main)
    target_compile_definitions(bendcap_threed_tests PRIVATE BENDCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # Test suites whose name ends in "Slow" carry the ctest label "slow" (excluded by scripts/test.sh).
    gtest_discover_tests(bendcap_threed_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Slow.*"
                         PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
    gtest_discover_tests(bendcap_threed_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*Slow.*"
                         PROPERTIES LABELS slow ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
endif()
