#!/usr/bin/env bash
# End-to-end check of the bendcap-axisym binary: a short run writes every output file; bad input
# exits 2 with a message naming the problem; an existing output directory is not overwritten.
set -u
bin="$1"
root="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$bin" "$root/data/cases/axisym/fig2_spheroid.toml" --set discretization.elements=16 --set time.t_end=0.02 \
  --set 'output.snapshots=[0.0, 0.02]' --out "$work/run" --quiet || fail "short run exited $?"
for f in timeseries.csv summary.json config.toml snapshots/meridian_t0.0000.csv snapshots/meridian_t0.0200.csv; do
  [ -s "$work/run/$f" ] || fail "missing $f"
done
head -1 "$work/run/timeseries.csv" | grep -qx 't,volume,area,a,b,D' || fail "timeseries header"
[ "$(wc -l < "$work/run/timeseries.csv")" -eq 4 ] || fail "timeseries rows (expected t = 0, 0.01, 0.02)"
grep -q '"solver": "axisym"' "$work/run/summary.json" || fail "summary solver"

# The resolved config reruns as is.
"$bin" "$work/run/config.toml" --dry-run > /dev/null || fail "config.toml does not rerun"

"$bin" "$root/data/cases/axisym/fig2_spheroid.toml" --set discretization.elements=16 --set time.t_end=0.02 --out "$work/run" --quiet 2> "$work/err"
[ $? -eq 2 ] || fail "existing output directory: expected exit 2"
grep -q "not empty" "$work/err" || fail "existing output directory: message"

"$bin" "$root/data/cases/axisym/fig2_spheroid.toml" --set fluid.viscosity=-1 --out "$work/bad" 2> "$work/err"
[ $? -eq 2 ] || fail "bad value: expected exit 2"
grep -q "fluid.viscosity" "$work/err" || fail "bad value: message should name fluid.viscosity"
echo "axisym CLI smoke test: 1 passed, 0 failed"
