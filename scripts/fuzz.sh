#!/usr/bin/env bash
# Fuzzes the configuration reader and the checkpoint reader with libFuzzer (clang, AddressSanitizer,
# UndefinedBehaviorSanitizer), each for SECONDS (default 60), as the ctests of label "fuzz":
#   ./scripts/fuzz.sh [SECONDS]
# Installs clang if missing, builds into build-fuzz/ (BUILD_DIR to change) and keeps the corpus
# there between runs; an input that crashes, hangs or trips a sanitizer fails the test and is saved
# in build-fuzz/common/fuzz/findings/. Not part of ./scripts/test.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
EXTRA_PACKAGES="clang" "$root/scripts/install_deps.sh"
export BUILD_DIR="${BUILD_DIR:-$root/build-fuzz}" BUILD_TYPE=RelWithDebInfo CXX=clang++
export EXTRA_CMAKE_ARGS="-DBENDCAP_FUZZ=ON -DBENDCAP_FUZZ_SECONDS=$seconds -DBENDCAP_BUILD_TESTS=OFF -DBENDCAP_BUILD_BENCHMARKS=OFF ${EXTRA_CMAKE_ARGS:-}"
"$root/scripts/build.sh"
ctest --test-dir "$BUILD_DIR" -L fuzz --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
