#!/usr/bin/env bash
# bendcap-validate --pair CASE: the paired comparison of a user's own case, anywhere, without a
# suite file; refusals (exit 2) for a case the axisymmetric solver cannot represent, for a case
# with a [discretization] (each solver has its own), for times past the run and for --pair options
# without --pair.
#   pair_case_test.sh BENDCAP_VALIDATE PHYSICS_CASE SOLVER_CASE (the latter with a [discretization])
set -u
validate="$1" relaxation="$2" solver_case="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cp "$relaxation" "$work/my case.toml"

"$validate" --pair "$work/my case.toml" --set time.t_end=0.05 --set time.dt=0.005 --level3d 1 --elements 16 --times 0.025,0.05 \
  --out "$work/out" --quiet > /dev/null 2> "$work/err" || fail "--pair exited $?: $(cat "$work/err")"
/usr/bin/env python3 - "$work/out/results.json" <<'EOF' || fail "results.json lacks a finite metric of the 3D run"
import json, math, sys
metrics = {m["name"]: m["value"] for c in json.load(open(sys.argv[1]))["checks"] for m in c["metrics"]
           if m["run"] == "3d-L1"}
for name in ("max_rel_diff_a", "max_rel_diff_b", "max_abs_diff_D"):
    value = metrics.get(name)
    if value is None or not math.isfinite(value):
        sys.exit(f"{name}: {value}")
EOF
for figure in history shapes; do
  [ -f "$work/out/figures/pair-my_case_$figure.png" ] || fail "no $figure figure"
done
grep -q '"status": "complete"' "$work/out/runs/pair-my_case-3d-L1/summary.json" || fail "the 3D run did not complete"

expect_refusal() {
  local text="$1"
  shift
  "$validate" "$@" --out "$work/refused" --quiet > /dev/null 2> "$work/err"
  local rc=$?
  [ $rc -eq 2 ] && grep -qF -- "$text" "$work/err" || fail "$* -> exit $rc, expected 2 with '$text': $(cat "$work/err")"
}
expect_refusal "the axisymmetric solver cannot run this case" --pair "$work/my case.toml" --set flow.kind=simple_shear
expect_refusal "flow.kind" --pair "$work/my case.toml" --set flow.kind=simple_shear
expect_refusal "has a [discretization] section" --pair "$solver_case"
expect_refusal "--times: 9 is outside [0, time.t_end" --pair "$work/my case.toml" --times 9
expect_refusal "--set requires --pair" --set time.t_end=1
[ ! -e "$work/refused" ] || fail "a refused invocation wrote its output directory"
echo "--pair: the user's case compared (a, b, D of the 3D run against the axisymmetric one), refusals exit 2"
