#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs the default test suite with ctest.
# Long validation runs carry the ctest label "slow" and are excluded here; run them with
#   ./scripts/test.sh --all        (everything)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
ctest_args=(--test-dir "${BUILD_DIR:-$root/build}" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)")
if [ "${1:-}" != "--all" ]; then ctest_args+=(-LE slow); fi
ctest "${ctest_args[@]}"
