# validation/ — the harness bendcap-validate (suites in data/suites/) and the benchmark binary.
add_executable(bendcap-validate
  validate_main.cpp suite.cpp run_pool.cpp run_data.cpp checks.cpp pair_check.cpp analytic_checks.cpp
  reference_check.cpp golden_check.cpp report_json.cpp report_text.cpp)
target_link_libraries(bendcap-validate PRIVATE bendcap::common bendcap::warnings)
target_compile_definitions(bendcap-validate PRIVATE BENDCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(BENDCAP_BUILD_BENCHMARKS AND TARGET bendcap_threed)
  add_executable(bendcap-bench bench.cpp)
  target_link_libraries(bendcap-bench PRIVATE bendcap::axisym bendcap::threed bendcap::warnings)
endif()
