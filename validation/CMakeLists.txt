# validation/ — the harness bendcap-validate (suites in data/suites/) and the benchmark binary.
add_library(bendcap_validation STATIC
  suite.cpp pair_case.cpp run_pool.cpp run_data.cpp checks.cpp pair_check.cpp family_check.cpp profile_check.cpp analytic_checks.cpp
  reference_check.cpp golden_check.cpp report_json.cpp report_text.cpp study.cpp study_table.cpp slurm_engine.cpp
  solver_configs.cpp)
add_library(bendcap::validation ALIAS bendcap_validation)
target_link_libraries(bendcap_validation PUBLIC bendcap::common PRIVATE bendcap::axisym_config bendcap::threed_config
                      bendcap::warnings)
add_executable(bendcap-validate validate_main.cpp)
target_link_libraries(bendcap-validate PRIVATE bendcap::validation bendcap::warnings)
target_compile_definitions(bendcap-validate PRIVATE BENDCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(BENDCAP_BUILD_BENCHMARKS AND TARGET bendcap_threed)
  find_package(LAPACK REQUIRED)  # dgeev for the spectra (dense_eigenvalues.hpp)
  add_executable(bendcap-bench bench.cpp contention_bench.cpp dense_eigenvalues.cpp integrator_bench.cpp
                               solver_process.cpp viscosity_ratio_bench.cpp)
  target_link_libraries(bendcap-bench PRIVATE bendcap::axisym bendcap::threed bendcap::warnings LAPACK::LAPACK)
  target_compile_definitions(bendcap-bench PRIVATE BENDCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(BENDCAP_BUILD_TESTS)
  add_executable(bendcap_validation_tests tests/harness_test.cpp tests/solver_config_test.cpp)
  target_link_libraries(bendcap_validation_tests PRIVATE bendcap::validation bendcap::axisym_config bendcap::threed_config
                        bendcap::warnings GTest::gtest_main)
  target_compile_definitions(bendcap_validation_tests PRIVATE BENDCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(bendcap_validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

  # The two solvers in one process (the harness compares them through their binaries).
  if(TARGET bendcap_threed AND TARGET bendcap_axisym)
    add_executable(bendcap_cross_solver_tests tests/cross_solver_test.cpp)
    target_link_libraries(bendcap_cross_solver_tests PRIVATE bendcap::axisym bendcap::threed bendcap::warnings
                          GTest::gtest_main)
    gtest_discover_tests(bendcap_cross_solver_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*Slow.*"
                         PROPERTIES LABELS slow ENVIRONMENT OMP_NUM_THREADS=1)
  endif()

  # The quick suite (~2-3 min on one thread): label validation, in the default run.
  add_test(NAME Validation.QuickSuite
           COMMAND bendcap-validate --suite quick --out ${PROJECT_BINARY_DIR}/validation/quick --quiet)
  set_tests_properties(Validation.QuickSuite PROPERTIES LABELS validation TIMEOUT 900 ENVIRONMENT OMP_NUM_THREADS=1)
  # The full suite (hours today): label slow, excluded by scripts/test.sh.
  add_test(NAME Validation.FullSuite
           COMMAND bendcap-validate --suite full --jobs 2 --out ${PROJECT_BINARY_DIR}/validation/full --quiet)
  set_tests_properties(Validation.FullSuite PROPERTIES LABELS slow TIMEOUT 36000 ENVIRONMENT OMP_NUM_THREADS=1)

  # Harness self-tests: a violated tolerance must fail (exit 1); bad usage exits 2 with a message.
  add_test(NAME Validation.FailingCheckExitsNonZero
           COMMAND sh -c "\"$0\" --suite \"$1\" --out \"$2\" --quiet; [ $? -eq 1 ] && grep -q '\"verdict\": \"FAIL\"' \"$2/results.json\""
                   $<TARGET_FILE:bendcap-validate> ${CMAKE_CURRENT_SOURCE_DIR}/tests/tight_tolerance.toml
                   ${PROJECT_BINARY_DIR}/validation/selftest-tight)
  add_test(NAME Validation.MissingCaseFileIsBadUsage
           COMMAND sh -c "\"$0\" --suite \"$1\" --out \"$2\" 2> \"$2.err\"; [ $? -eq 2 ] && grep -q 'no_such_case.toml does not exist' \"$2.err\""
                   $<TARGET_FILE:bendcap-validate> ${CMAKE_CURRENT_SOURCE_DIR}/tests/missing_case.toml
                   ${PROJECT_BINARY_DIR}/validation-selftest-missing)
  add_test(NAME Validation.UnknownSuiteIsBadUsage
           COMMAND sh -c "\"$0\" --suite no-such-suite --out \"$1\" 2> \"$1.err\"; [ $? -eq 2 ] && grep -q 'unknown suite or check' \"$1.err\""
                   $<TARGET_FILE:bendcap-validate> ${PROJECT_BINARY_DIR}/validation-selftest-unknown)
  # The bad suite corpus (data/cases/bad/suites/) and bad --var: exit 2 before any run, nothing written.
  add_test(NAME Validation.BadSuitesAreRefusedBeforeAnyRun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/bad_suites_test.sh $<TARGET_FILE:bendcap-validate>
                   ${PROJECT_SOURCE_DIR}/data/cases/bad/suites)
  # Runs started at once into one directory, and harnesses with one --out: one each, the others exit 2.
  add_test(NAME Validation.ConcurrentUseOneRunPerDirectory
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/concurrent_use_test.sh $<TARGET_FILE:bendcap-validate>
                   $<TARGET_FILE:bendcap-axisym> ${CMAKE_CURRENT_SOURCE_DIR}/tests/two_runs.toml
                   ${PROJECT_SOURCE_DIR}/data/cases/axisym/drop_l2.toml)
  # The figure step without a shell: any output path; a failure exits 1 and is reported.
  add_test(NAME Validation.FigureStepTakesAnyPathAndReportsFailure
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/figure_step_test.sh $<TARGET_FILE:bendcap-validate>
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests/two_runs.toml)
  # validation.md, the page of docs/validation.md: every check, nothing of the machine or the run.
  add_test(NAME Validation.DocsPageHasEveryCheckAndNothingOfTheMachine
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs_page_test.sh $<TARGET_FILE:bendcap-validate>
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests/two_runs.toml)
  # --study FILE: a grid of runs tabled; interrupted and continued, it equals an uninterrupted study.
  add_test(NAME Validation.StudyTablesResumesAndSkipsCompleteRuns
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/study_test.sh $<TARGET_FILE:bendcap-validate>
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests/small_study.toml)
  # The shipped G x kappa_hat study at level 2 (20 runs, about 2 min on 2 cores): label validation.
  add_test(NAME Validation.CapillaryStudyAtLevel2
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/capillary_study_test.sh $<TARGET_FILE:bendcap-validate>
                   ${PROJECT_SOURCE_DIR}/data/studies/capillary-G-kappa.toml)
  set_tests_properties(Validation.CapillaryStudyAtLevel2 PROPERTIES LABELS validation TIMEOUT 900
                       ENVIRONMENT OMP_NUM_THREADS=1)
  # --engine slurm on a one-node cluster the test starts (exit 77, skipped, where it cannot).
  add_test(NAME Validation.SlurmEngineEqualsLocal
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/slurm_test.sh $<TARGET_FILE:bendcap-validate>
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests/small_study.toml)
  set_tests_properties(Validation.SlurmEngineEqualsLocal PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1800
                       ENVIRONMENT OMP_NUM_THREADS=1)
  # --pair CASE: a user's own case compared without a suite file.
  add_test(NAME Validation.PairOfAUsersCase
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/pair_case_test.sh $<TARGET_FILE:bendcap-validate>
                   ${PROJECT_SOURCE_DIR}/data/cases/pair/fig2_spheroid.toml
                   ${PROJECT_SOURCE_DIR}/data/cases/threed/fig2_spheroid.toml)
  # cmake --install, a consumer of the package, and the installed harness.
  add_test(NAME Install.PackageConsumerAndInstalledHarness
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Install.PackageConsumerAndInstalledHarness PROPERTIES TIMEOUT 600)
  set_tests_properties(Validation.FailingCheckExitsNonZero Validation.MissingCaseFileIsBadUsage Validation.UnknownSuiteIsBadUsage
                       Install.PackageConsumerAndInstalledHarness
                       Validation.PairOfAUsersCase
                       Validation.BadSuitesAreRefusedBeforeAnyRun Validation.ConcurrentUseOneRunPerDirectory
                       Validation.FigureStepTakesAnyPathAndReportsFailure
                       Validation.DocsPageHasEveryCheckAndNothingOfTheMachine Validation.StudyTablesResumesAndSkipsCompleteRuns
                       PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
endif()
