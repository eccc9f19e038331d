#!/usr/bin/env bash
# Configures and builds bendcap (Release by default) into build/. Used by demo.sh and test.sh.
#   BUILD_DIR=...  BUILD_TYPE=Debug|Release|RelWithDebInfo  EXTRA_CMAKE_ARGS="..."
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
build_type="${BUILD_TYPE:-Release}"
jobs="$(nproc 2>/dev/null || echo 2)"
# shellcheck disable=SC2086
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" ${EXTRA_CMAKE_ARGS:-} >/dev/null
cmake --build "$build_dir" -j "$jobs"
