#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs the default test suite with ctest.
# Long validation runs carry the ctest label "slow" and are excluded here; run them with
#   ./scripts/test.sh --all        (everything)
# With --sanitize: builds RelWithDebInfo with AddressSanitizer and UndefinedBehaviorSanitizer
# (cmake -DBENDCAP_SANITIZE=ON) into build-sanitize/ and runs the unit tests there (labels slow,
# validation and slurm excluded: the validation suite reruns the same code paths for minutes, and
# the Slurm test's study runs the sanitized solvers four times over, about 70 s a run; the study
# test covers the same harness code); any report fails the test that produced it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
mode="${1:-}"
if [ "$mode" = "--sanitize" ]; then
  export BUILD_DIR="${BUILD_DIR:-$root/build-sanitize}" BUILD_TYPE=RelWithDebInfo
  export EXTRA_CMAKE_ARGS="-DBENDCAP_SANITIZE=ON -DBENDCAP_BUILD_BENCHMARKS=OFF ${EXTRA_CMAKE_ARGS:-}"
  # halt_on_error: the first report ends the process with a non-zero exit code.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
fi
"$root/scripts/build.sh"
ctest_args=(--test-dir "${BUILD_DIR:-$root/build}" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)")
case "$mode" in
  --all) ;;
  --sanitize) ctest_args+=(-LE "slow|validation|slurm") ;;
  *) ctest_args+=(-LE slow) ;;
esac
ctest "${ctest_args[@]}"
