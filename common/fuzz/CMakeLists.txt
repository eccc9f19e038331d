# Fuzz targets (BENDCAP_FUZZ=ON, clang only): libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer over the configuration reader and the checkpoint reader.
# scripts/fuzz.sh builds them into build-fuzz/ and runs them as the ctests of label "fuzz", each for
# BENDCAP_FUZZ_SECONDS, starting from the seed corpus (data/cases/ for configurations, data/fuzz/
# for checkpoints) and keeping what it learns in build-fuzz/common/fuzz/corpus/. An input that
# crashes, hangs past 10 s or trips a sanitizer fails the test and is saved under findings/.
set(BENDCAP_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest")
set(_seeds_config ${PROJECT_SOURCE_DIR}/data/cases)
set(_seeds_checkpoint ${PROJECT_SOURCE_DIR}/data/fuzz/checkpoints)
foreach(_target config checkpoint)
  add_executable(${_target}_fuzzer ${_target}_fuzzer.cpp)
  target_link_libraries(${_target}_fuzzer PRIVATE bendcap::common bendcap::axisym_config bendcap::threed_config
                        bendcap::warnings)
  target_link_options(${_target}_fuzzer PRIVATE -fsanitize=fuzzer)
  set(_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${_target})
  set(_findings ${CMAKE_CURRENT_BINARY_DIR}/findings)
  file(MAKE_DIRECTORY ${_corpus} ${_findings})
  add_test(NAME Fuzz.${_target}
           COMMAND ${_target}_fuzzer -max_total_time=${BENDCAP_FUZZ_SECONDS} -timeout=10 -print_final_stats=1
                   -artifact_prefix=${_findings}/${_target}- ${_corpus} ${_seeds_${_target}})
  math(EXPR _limit "${BENDCAP_FUZZ_SECONDS} + 120")
  set_tests_properties(Fuzz.${_target} PROPERTIES LABELS fuzz TIMEOUT ${_limit})
endforeach()
