#!/usr/bin/env bash
# cmake --install into a temporary prefix; then a code outside the tree finds the package
# (find_package(bendcap)), builds against bendcap::axisym and bendcap::threed and evaluates each
# solver once; and the installed bendcap-validate runs a quick check from the installed data.
#   install_test.sh BUILD_DIR SOURCE_DIR
set -u
build="$1" source="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || fail "cmake --install: $(tail -5 "$work/install.log")"
for f in bin/bendcap-axisym bin/bendcap-3d bin/bendcap-validate include/bendcap/threed/capsule_model.hpp \
         lib/cmake/bendcap/bendcapConfig.cmake share/bendcap/data/suites/quick.toml share/bendcap/scripts/plot_figures.py; do
  [ -e "$work/prefix/$f" ] || fail "not installed: $f"
done
cmake -S "$source/validation/tests/install_consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" 2>&1 || fail "find_package(bendcap): $(tail -8 "$work/configure.log")"
cmake --build "$work/consumer" > "$work/build.log" 2>&1 || fail "building the consumer: $(grep -m5 error "$work/build.log")"
"$work/consumer/consumer" || fail "the consumer exited $?"

# The installed harness, away from the source tree: its data come from PREFIX/share/bendcap.
cd "$work"
"$work/prefix/bin/bendcap-validate" --suite drop-rate-axisym --out "$work/validation" --quiet > "$work/validate.log" 2>&1 ||
  fail "the installed bendcap-validate exited $?: $(tail -5 "$work/validate.log")"
grep -q '^  "verdict": "pass"' "$work/validation/results.json" || fail "the installed harness's check did not pass"
grep -qF "$work/prefix/bin/bendcap-axisym" "$work/validation/results.json" || fail "the installed harness ran other binaries"
ls "$work/validation/figures/"*.png > /dev/null 2>&1 || fail "the installed harness drew no figures"
echo "install: binaries, libraries, headers, data and package installed; a consumer built and ran both solvers; the installed harness passed drop-rate-axisym"
