# bendcap::axisym — the meridional boundary-element solver, and the bendcap-axisym binary.
# The solver's configuration alone (axisym/config.hpp), for the harness that reads its runs.
add_library(bendcap_axisym_config STATIC config.cpp)
add_library(bendcap::axisym_config ALIAS bendcap_axisym_config)
target_link_libraries(bendcap_axisym_config PUBLIC bendcap::common PRIVATE bendcap::warnings)
if(BENDCAP_FUZZ)
  return()  # a fuzzing build needs only the configuration
endif()
add_library(bendcap_axisym STATIC
  ring_kernels.cpp meridian_basis.cpp meridian_quadrature.cpp membrane_mechanics.cpp double_layer_operator.cpp
  boundary_integral.cpp
  capsule_model.cpp)
add_library(bendcap::axisym ALIAS bendcap_axisym)
target_link_libraries(bendcap_axisym PUBLIC bendcap::common bendcap::axisym_config PRIVATE Boost::headers bendcap::warnings)
if(OpenMP_CXX_FOUND)
  target_link_libraries(bendcap_axisym PUBLIC OpenMP::OpenMP_CXX)
endif()

add_executable(bendcap-axisym main.cpp)
target_link_libraries(bendcap-axisym PRIVATE bendcap::axisym bendcap::warnings)

if(BENDCAP_BUILD_TESTS)
  file(GLOB BENDCAP_AXISYM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(bendcap_axisym_tests ${BENDCAP_AXISYM_TESTS})
  target_link_libraries(bendcap_axisym_tests PRIVATE bendcap::axisym bendcap::warnings GTest::gtest_main)
  target_compile_definitions(bendcap_axisym_tests PRIVATE BENDCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Test suites whose name ends in "Slow" carry the ctest label "slow" (excluded by scripts/test.sh).
  gtest_discover_tests(bendcap_axisym_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Slow.*" PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
  gtest_discover_tests(bendcap_axisym_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*Slow.*" PROPERTIES LABELS slow ENVIRONMENT OMP_NUM_THREADS=1)
endif()

if(BENDCAP_BUILD_TESTS)
  add_test(NAME AxisymCli.SmokeRun
           COMMAND ${PROJECT_SOURCE_DIR}/common/tests/solver_cli_smoke_test.sh $<TARGET_FILE:bendcap-axisym> axisym
                   ${PROJECT_SOURCE_DIR}/data/cases/axisym/fig2_spheroid.toml "t,volume,area,a,b,D,mode_2,mode_3,mode_4,mode_5,mode_6,dimple"
                   snapshots/meridian_t0.0000.csv snapshots/meridian_t0.0200.csv
                   -- --set discretization.elements=16 --set time.t_end=0.02 --set "output.snapshots=[0.0, 0.02]")
  set_tests_properties(AxisymCli.SmokeRun PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)

  # The unstable run, restart, interruption and bad-invocation tests: common/tests/CliTests.cmake.
endif()
