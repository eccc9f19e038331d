# End-to-end tests of the solver binaries' long-run machinery (README "Long runs"): restart bit
# for bit, interruption by a signal, the diagnosis of an unstable run, bad invocations, two runs
# into one directory. Each runs a tiny case for a few steps (a second or two). Included from the
# top-level CMakeLists.txt once the binaries are defined.
set(_tests ${PROJECT_SOURCE_DIR}/common/tests)
set(_axisym_case ${PROJECT_SOURCE_DIR}/data/cases/axisym/fig2_spheroid.toml)
set(_threed_case ${PROJECT_SOURCE_DIR}/data/cases/threed/fig2_spheroid.toml)
set(_cli_tests)

# bendcap_cli_test(NAME SCRIPT BINARY ARGS...)
function(bendcap_cli_test name script binary)
  add_test(NAME ${name} COMMAND ${_tests}/${script} $<TARGET_FILE:${binary}> ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 120)
endfunction()

# axisym: 16 elements; rkc and euler.
bendcap_cli_test(AxisymCli.RestartIsBitForBitRkc restart_test.sh bendcap-axisym ${_axisym_case} 4
                 -- --set discretization.elements=16 --set time.integrator=rkc)
bendcap_cli_test(AxisymCli.RestartIsBitForBitEuler restart_test.sh bendcap-axisym ${_axisym_case} 4
                 -- --set discretization.elements=16 --set time.integrator=euler --set bending.modulus=0.05)
bendcap_cli_test(AxisymCli.RestartIsBitForBitLambda5 restart_test.sh bendcap-axisym ${_axisym_case} 3
                 -- --set discretization.elements=16 --set time.integrator=rk2 --set fluid.viscosity_ratio=5)
bendcap_cli_test(AxisymCli.SigtermWritesACheckpointAndExits130 interrupt_test.sh bendcap-axisym ${_axisym_case} TERM
                 -- --set discretization.elements=16)
# Explicit Euler far beyond its stable step: exit 3, the diagnosis, a restartable last good state.
bendcap_cli_test(AxisymCli.UnstableRunStopsWithDiagnosis unstable_run_test.sh bendcap-axisym ${_axisym_case}
                 -- --set time.integrator=euler --set time.dt=1e-2 --set discretization.elements=32)
bendcap_cli_test(AxisymCli.BadInvocations bad_invocations_test.sh bendcap-axisym ${_axisym_case}
                 -- --set discretization.elements=16)
# The same outputs bit for bit on 1 and 2 threads (what the thread governor relies on); 64
# elements, so that the interpolations split into several blocks.
bendcap_cli_test(AxisymCli.SameOutputsOnOneAndTwoThreads thread_count_test.sh bendcap-axisym ${_axisym_case} 3
                 -- --set discretization.elements=64)
bendcap_cli_test(AxisymCli.SameOutputsOnOneAndTwoThreadsLambda5 thread_count_test.sh bendcap-axisym ${_axisym_case} 2
                 -- --set discretization.elements=32 --set fluid.viscosity_ratio=5)
# --resume: the same command line again continues, starts over or leaves a run alone.
bendcap_cli_test(AxisymCli.ResumeContinuesStartsOverOrRefuses resume_test.sh bendcap-axisym ${_axisym_case}
                 -- --set discretization.elements=16)
# Progress lines in a log (stderr not a terminal).
bendcap_cli_test(AxisymCli.ProgressLinesInALog progress_lines_test.sh bendcap-axisym ${_axisym_case}
                 -- --set discretization.elements=16)
# Two runs at once into one directory: the directory lock lets one run (exit 0), refuses the other (2).
bendcap_cli_test(AxisymCli.ConcurrentRunsIntoOneDirectoryOneIsRefused concurrent_runs_test.sh bendcap-axisym
                 ${_axisym_case} 1024 -- --set discretization.elements=16)

if(TARGET bendcap-3d)
  # Level 2 with the spectral mechanics (degree 10: the transforms split into several blocks).
  bendcap_cli_test(ThreedCli.SameOutputsOnOneAndTwoThreads thread_count_test.sh bendcap-3d ${_threed_case} 2
                   -- --set discretization.level=2)
  bendcap_cli_test(ThreedCli.SameOutputsOnOneAndTwoThreadsLambda5 thread_count_test.sh bendcap-3d ${_threed_case} 1
                   -- --set discretization.level=1 --set fluid.viscosity_ratio=5 --set time.integrator=euler)
  # 3D: level 0 or 1 (8 or 32 elements); lambda = 5 so that the GMRES warm start carries over the
  # restart (rkc at level 0: its power iterations make it the costliest, above all under --sanitize).
  bendcap_cli_test(ThreedCli.RestartIsBitForBitRkc restart_test.sh bendcap-3d ${_threed_case} 3
                   -- --set discretization.level=0 --set time.integrator=rkc --set fluid.viscosity_ratio=5)
  bendcap_cli_test(ThreedCli.RestartIsBitForBitEuler restart_test.sh bendcap-3d ${_threed_case} 3
                   -- --set discretization.level=1 --set time.integrator=euler --set fluid.viscosity_ratio=5)
  bendcap_cli_test(ThreedCli.SigintWritesACheckpointAndExits130 interrupt_test.sh bendcap-3d ${_threed_case} INT
                   -- --set discretization.level=1)
  bendcap_cli_test(ThreedCli.SigintInsideALongStepStopsWithinSeconds interrupt_long_step_test.sh bendcap-3d
                   ${_threed_case} -- --set discretization.level=3 --set fluid.viscosity_ratio=5
                   --set time.integrator=rkc --set time.dt=0.025 --set time.t_end=0.05)
  bendcap_cli_test(ThreedCli.UnstableRunStopsWithDiagnosis unstable_run_test.sh bendcap-3d ${_threed_case}
                   -- --set time.integrator=euler --set time.dt=0.2 --set time.t_end=3 --set discretization.level=2)
  bendcap_cli_test(ThreedCli.BadInvocations bad_invocations_test.sh bendcap-3d ${_threed_case}
                   -- --set discretization.level=1)
endif()
