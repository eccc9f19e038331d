# validation/ — benchmarks now; the harness comparing both solvers comes here (issue 4).
if(BENDCAP_BUILD_BENCHMARKS AND TARGET bendcap_threed)
  add_executable(bendcap-bench bench.cpp)
  target_link_libraries(bendcap-bench PRIVATE bendcap::axisym bendcap::threed bendcap::warnings)
endif()
