#!/usr/bin/env bash
# End-to-end check of a solver binary: a short run writes every output file; the resolved config
# reruns; bad input exits 2 with a message naming the problem; an existing output directory is
# not overwritten.
#   solver_cli_smoke_test.sh BINARY SOLVER_NAME CASE_FILE "HEADER" FILE... -- --set OVERRIDES...
set -u
bin="$1" solver="$2" case_file="$3" header="$4"
shift 4
files=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do files+=("$1"); shift; done
[ $# -gt 0 ] && shift
overrides=("$@")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$bin" "$case_file" "${overrides[@]}" --out "$work/run" --quiet || fail "short run exited $?"
for f in timeseries.csv summary.json config.toml "${files[@]}"; do
  [ -s "$work/run/$f" ] || fail "missing $f"
done
head -1 "$work/run/timeseries.csv" | grep -qx "$header" || fail "timeseries header: $(head -1 "$work/run/timeseries.csv")"
grep -q "\"solver\": \"$solver\"" "$work/run/summary.json" || fail "summary solver"
"$bin" "$work/run/config.toml" --dry-run > /dev/null || fail "config.toml does not rerun"

"$bin" "$case_file" "${overrides[@]}" --out "$work/run" --quiet 2> "$work/err"
[ $? -eq 2 ] || fail "existing output directory: expected exit 2"
grep -q "not empty" "$work/err" || fail "existing output directory: message"

"$bin" "$case_file" --set fluid.viscosity=-1 --out "$work/bad" 2> "$work/err"
[ $? -eq 2 ] || fail "bad value: expected exit 2"
grep -q "fluid.viscosity" "$work/err" || fail "bad value: message should name fluid.viscosity"
echo "$solver CLI smoke test: 1 passed, 0 failed"
