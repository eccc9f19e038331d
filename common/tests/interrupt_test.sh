#!/usr/bin/env bash
# SIGTERM (and SIGINT) stop a running solver after a whole step: exit code 130, a checkpoint, the
# outputs flushed, summary.json marked "interrupted", the restart command on stderr; the
# checkpoint then continues the run to its end.
#   interrupt_test.sh BINARY CASE_FILE SIGNAL -- --set OVERRIDES...
# The step is dt = 2^-10 (exact in binary), so that the restart may set t_end = k dt.
set -u
bin="$1" case_file="$2" sig="$3"
shift 3
source "$(dirname "${BASH_SOURCE[0]}")/solver_test_lib.sh"

# Long enough (1e6 steps) never to finish by itself.
"$bin" "$case_file" "${overrides[@]}" --set time.dt=$dt --set time.t_end=1024 --set output.every=$dt \
  --set "output.snapshots=[]" --out "$work/run" --quiet 2> "$work/err" &
pid=$!
# Wait (at most 20 s) until three whole steps are on disk: the header, t = 0 and steps 1-3. The
# signal then abandons the step in progress, so the checkpoint holds step 3 or later.
for _ in $(seq 1 200); do
  [ -f "$work/run/timeseries.csv" ] && [ "$(wc -l < "$work/run/timeseries.csv")" -ge 5 ] && break
  sleep 0.1
done
grep -q '"status": "running"' "$work/run/summary.json" || fail "summary.json is not marked running during the run"
kill -s "$sig" $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || fail "expected exit code 130 after SIG$sig, got $rc: $(cat "$work/err")"
grep -q "interrupted by SIG$sig" "$work/err" || fail "the message does not name the signal: $(cat "$work/err")"
grep -qF -- "--restart $work/run/checkpoint.bin --out $work/run" "$work/err" || fail "no restart command: $(cat "$work/err")"
grep -q '"status": "interrupted"' "$work/run/summary.json" || fail "summary.json is not marked interrupted"
step="$(grep -a -m1 '^step: ' "$work/run/checkpoint.bin" | cut -d' ' -f2)"
[ -n "$step" ] && [ "$step" -ge 3 ] || fail "checkpoint step '$step'"
rows="$(($(wc -l < "$work/run/timeseries.csv") - 1))"
[ "$rows" -eq $((step + 1)) ] || fail "timeseries.csv has $rows rows, the checkpoint is at step $step"

# Continue three more steps, in the same directory.
t_end="$(awk -v k=$((step + 3)) 'BEGIN { printf "%.17g", k / 1024 }')"
"$bin" --restart "$work/run/checkpoint.bin" --set time.t_end="$t_end" --out "$work/run" --quiet ||
  fail "the restart exited $?"
grep -q '"status": "complete"' "$work/run/summary.json" || fail "summary.json is not marked complete after the restart"
rows="$(($(wc -l < "$work/run/timeseries.csv") - 1))"
[ "$rows" -eq $((step + 4)) ] || fail "after the restart timeseries.csv has $rows rows, expected $((step + 4))"
[ "$(cut -d, -f1 "$work/run/timeseries.csv" | sort -u | wc -l)" -eq $((rows + 1)) ] || fail "duplicate rows"
head -1 "$work/run/timeseries.csv" | grep -q '^t,volume,' || fail "the header is lost"
echo "interrupt test ($(basename "$bin"), SIG$sig): exit 130 at step $step, restart completed to step $((step + 3))"
