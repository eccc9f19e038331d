#!/usr/bin/env bash
# A deliberately unstable run (explicit Euler with a step far too large) must stop with exit code
# 3 and a diagnosis naming the step, the time, the failed check, the last good state and the
# likely cure; summary.json says "failed"; the last good state is a checkpoint that --restart
# accepts (continuing it reproduces the same failure at the same step: bit for bit) plus a
# readable shape snapshot. The cure names the solver's own resolution key.
#   unstable_run_test.sh BINARY CASE_FILE -- --set OVERRIDES...
set -u
bin="$1" case_file="$2"
shift 2
source "$(dirname "${BASH_SOURCE[0]}")/solver_test_lib.sh"

"$bin" "$case_file" "${overrides[@]}" --out "$work/run" --quiet 2> "$work/err"
rc=$?
[ $rc -eq 3 ] || fail "expected exit code 3, got $rc: $(cat "$work/err")"
case "$bin" in
  *axisym) resolution_key="discretization.elements" ;;
  *) resolution_key="discretization.level" ;;
esac
for text in "numerical trouble: step " "(t = " "failed the check: " "last good state (step " \
            "$work/run/last_good_checkpoint.bin" "likely cure: a smaller time.dt" "rkc" \
            "finer mesh ($resolution_key)"; do
  grep -qF "$text" "$work/err" || fail "the message lacks '$text': $(cat "$work/err")"
done
grep -q '"status": "failed"' "$work/run/summary.json" || fail "summary.json is not marked failed"
grep -q '"trouble": ' "$work/run/summary.json" || fail "summary.json does not say what failed"
[ -s "$work/run/timeseries.csv" ] || fail "no timeseries.csv"
shape="$(ls "$work/run/last_good/"*.csv 2> /dev/null | head -1)"
[ -n "$shape" ] || fail "no shape snapshot of the last good state in last_good/"
[ "$(head -1 "$shape" | tr -cd ',' | wc -c)" -ge 1 ] || fail "the last good shape is not a CSV table"
[ "$(wc -l < "$shape")" -ge 3 ] || fail "the last good shape has no rows"

# The last good state restarts (into a new directory) and fails again at the same step.
"$bin" --restart "$work/run/last_good_checkpoint.bin" --out "$work/again" --quiet 2> "$work/err2"
rc=$?
[ $rc -eq 3 ] || fail "restart from the last good state: expected exit 3 again, got $rc: $(cat "$work/err2")"
first="$(grep -o 'step [0-9]* (t = [^)]*) failed the check: [a-z -]*' "$work/err")"
again="$(grep -o 'step [0-9]* (t = [^)]*) failed the check: [a-z -]*' "$work/err2")"
[ -n "$first" ] && [ "$first" = "$again" ] || fail "the restart failed differently: '$first' then '$again'"
echo "unstable run test ($(basename "$bin")): $first; exit 3; the last good state restarts"
