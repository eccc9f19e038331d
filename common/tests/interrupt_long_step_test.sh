#!/usr/bin/env bash
# A signal inside a long step stops the run within seconds, not at the end of the step: the step
# in progress is abandoned, the checkpoint holds the last whole step (here step 0, the initial
# state), exit code 130, summary.json marked "interrupted".
#   interrupt_long_step_test.sh BINARY CASE_FILE -- --set OVERRIDES...
# The overrides make the first step long: 3D level 3 at lambda = 5 with rkc, whose first step
# estimates the spectral radius (about 55 evaluations, each a GMRES solve: about 7 s on one core
# of the project's machine). The signal comes 1 s after the setup; the longest stretch between
# two safe points is one GMRES iteration (0.03 s here, under 1 s with the sanitizers).
set -u
bin="$1" case_file="$2"
shift 2
source "$(dirname "${BASH_SOURCE[0]}")/solver_test_lib.sh"

"$bin" "$case_file" "${overrides[@]}" --set "output.snapshots=[]" --out "$work/run" --quiet 2> "$work/err" &
pid=$!
for _ in $(seq 1 600); do  # the setup: at most 60 s
  grep -qs '"status": "running"' "$work/run/summary.json" && break
  sleep 0.1
done
sleep 1
kill -s INT $pid
sent=$(date +%s%N)
wait $pid
rc=$?
response_ms=$((($(date +%s%N) - sent) / 1000000))
[ $rc -eq 130 ] || fail "expected exit code 130 after SIGINT, got $rc: $(cat "$work/err")"
[ $response_ms -le 5000 ] || fail "the run took $response_ms ms to stop after SIGINT, expected at most 5000"
grep -q '"status": "interrupted"' "$work/run/summary.json" || fail "summary.json is not marked interrupted"
step="$(grep -a -m1 '^step: ' "$work/run/checkpoint.bin" | cut -d' ' -f2)"
[ "$step" = 0 ] || fail "the checkpoint is at step '$step', expected 0 (the first step abandoned)"
[ "$(wc -l < "$work/run/timeseries.csv")" -eq 2 ] || fail "timeseries.csv should hold the header and the row of t = 0"
echo "interrupt inside a long step ($(basename "$bin")): exit 130 after $response_ms ms, checkpoint at step 0"
