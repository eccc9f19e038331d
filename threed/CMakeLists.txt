# bendcap::threed — the 3D boundary-element solver on six-node curved triangles, and bendcap-3d.
file(GLOB BENDCAP_THREED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER BENDCAP_THREED_SOURCES EXCLUDE REGEX ".*/(main|config)\\.cpp$")
# The 3D solver's configuration alone (threed/config.hpp), for the harness that reads its runs.
add_library(bendcap_threed_config STATIC config.cpp)
add_library(bendcap::threed_config ALIAS bendcap_threed_config)
target_link_libraries(bendcap_threed_config PUBLIC bendcap::common PRIVATE bendcap::warnings)
if(BENDCAP_FUZZ)
  return()  # a fuzzing build needs only the configuration
endif()
add_library(bendcap_threed STATIC ${BENDCAP_THREED_SOURCES})
add_library(bendcap::threed ALIAS bendcap_threed)
target_link_libraries(bendcap_threed PUBLIC bendcap::common bendcap::threed_config PRIVATE Boost::headers bendcap::warnings)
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
    target_link_libraries(bendcap_threed_tests PRIVATE bendcap::threed bendcap::warnings Boost::headers
                          GTest::gtest_main)
    target_compile_definitions(bendcap_threed_tests PRIVATE BENDCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # Test suites whose name ends in "Slow" carry the ctest label "slow" (excluded by scripts/test.sh).
    gtest_discover_tests(bendcap_threed_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Slow.*"
                         PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
    gtest_discover_tests(bendcap_threed_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*Slow.*"
                         PROPERTIES LABELS slow ENVIRONMENT OMP_NUM_THREADS=1)
    add_test(NAME ThreedCli.SmokeRun
             COMMAND ${PROJECT_SOURCE_DIR}/common/tests/solver_cli_smoke_test.sh $<TARGET_FILE:bendcap-3d> threed
                     ${PROJECT_SOURCE_DIR}/data/cases/threed/fig2_spheroid.toml
                     "t,volume,area,a,b,D,mode_2,mode_3,mode_4,mode_5,mode_6,D_xy,theta_xy,tt_angle,tt_frequency,tt_frequency_orbit,gmres_iterations,gmres_residual"
                     snapshots/trace_z0_t0.0000.csv snapshots/capsule_t0.0000.vtu snapshots/capsule_t0.0020.vtu
                     -- --set discretization.level=1 --set time.t_end=0.002 --set "output.snapshots=[0.0, 0.002]")
    set_tests_properties(ThreedCli.SmokeRun PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
    # The snapshots as a ParaView time series, read by VTK's own reader (skipped without python3-vtk9).
    add_test(NAME ThreedCli.SnapshotsAreAParaViewTimeSeries
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/paraview_series_test.sh $<TARGET_FILE:bendcap-3d>
                     ${PROJECT_SOURCE_DIR}/data/cases/threed/fig2_spheroid.toml)
    set_tests_properties(ThreedCli.SnapshotsAreAParaViewTimeSeries
                         PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1 SKIP_RETURN_CODE 77)
  endif()
endif()
