#!/usr/bin/env bash
# A run of 2N steps equals, bit for bit, N steps + a restart from the checkpoint + N more steps:
# the same timeseries.csv (byte for byte) and the same final state (the state checksum in the
# checkpoint header), restarting both into the checkpoint's own directory and into a new one.
#   restart_test.sh BINARY CASE_FILE N -- --set OVERRIDES...
# The step is dt = 2^-10, exact in binary, so that t_end = k dt gives the same step for any k.
set -u
bin="$1" case_file="$2" n="$3"
shift 3
source "$(dirname "${BASH_SOURCE[0]}")/solver_test_lib.sh"
t_half="$(awk -v n="$n" 'BEGIN { printf "%.17g", n / 1024 }')"
t_full="$(awk -v n="$n" 'BEGIN { printf "%.17g", 2 * n / 1024 }')"
common=(--set time.dt="$dt" --set output.every="$dt" --set "output.snapshots=[$t_full]" --quiet)

"$bin" "$case_file" "${overrides[@]}" "${common[@]}" --set time.t_end="$t_full" --out "$work/straight" ||
  fail "the straight run exited $?"
"$bin" "$case_file" "${overrides[@]}" "${common[@]}" --set time.t_end="$t_half" --out "$work/split" ||
  fail "the first half exited $?"
cp -r "$work/split" "$work/split_copy"
# Into the checkpoint's own directory (no --overwrite needed), taking the config from the checkpoint.
"$bin" --restart "$work/split/checkpoint.bin" --set time.t_end="$t_full" --out "$work/split" --quiet ||
  fail "the restart into the same directory exited $?"
# Into a new directory, with the config file given again.
"$bin" "$case_file" "${overrides[@]}" "${common[@]}" --set time.t_end="$t_full" \
  --restart "$work/split_copy/checkpoint.bin" --out "$work/elsewhere" || fail "the restart into a new directory exited $?"

state() { grep -a -m1 '^state_fnv1a64: ' "$1/checkpoint.bin"; }
evaluations() { grep -m1 '"velocity_evaluations"' "$1/summary.json"; }
step() { grep -a -m1 '^step: ' "$1/checkpoint.bin"; }
rows="$(($(wc -l < "$work/straight/timeseries.csv") - 1))"
[ "$rows" -eq $((2 * n + 1)) ] || fail "the straight run has $rows rows, expected $((2 * n + 1))"
for run in split elsewhere; do
  cmp -s "$work/straight/timeseries.csv" "$work/$run/timeseries.csv" ||
    fail "$run: timeseries.csv differs from the straight run: $(diff "$work/straight/timeseries.csv" "$work/$run/timeseries.csv" | head -5)"
  [ "$(state "$work/straight")" = "$(state "$work/$run")" ] || fail "$run: the final state differs"
  [ "$(step "$work/$run")" = "step: $((2 * n))" ] || fail "$run: $(step "$work/$run"), expected step $((2 * n))"
  grep -q '"status": "complete"' "$work/$run/summary.json" || fail "$run: summary.json is not marked complete"
  # The integrator's state travels too: the velocity evaluations (rkc: power iterations) add up.
  [ "$(evaluations "$work/straight")" = "$(evaluations "$work/$run")" ] ||
    fail "$run: $(evaluations "$work/$run"), the straight run $(evaluations "$work/straight")"
done
last_snapshot="$(cd "$work/straight/snapshots" && ls | tail -1)"
cmp -s "$work/straight/snapshots/$last_snapshot" "$work/split/snapshots/$last_snapshot" || fail "the final snapshot differs"
echo "restart test ($(basename "$bin") ${overrides[*]}): 2x$n steps = $n + restart + $n, bit for bit"
