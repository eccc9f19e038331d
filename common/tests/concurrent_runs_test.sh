#!/usr/bin/env bash
# Two runs started at once into one empty output directory: the directory lock
# (DIR/.bendcap.lock) lets exactly one through (exit 0); the other exits 2 naming the holder's
# pid, and leaves the winner's timeseries.csv intact (byte for byte that of a run alone).
#   concurrent_runs_test.sh BINARY CASE_FILE STEPS -- --set OVERRIDES...   (a case of ~0.5 s)
set -u
bin="$1" case_file="$2" steps="$3"
shift 3
source "$(dirname "${BASH_SOURCE[0]}")/solver_test_lib.sh"
t_end="$(awk -v n="$steps" 'BEGIN { printf "%.17g", n / 1024 }')"
args=("$case_file" "${overrides[@]}" --set time.dt=$dt --set time.t_end="$t_end" --set output.every=$dt
      --set "output.snapshots=[]" --quiet)

"$bin" "${args[@]}" --out "$work/alone" || fail "the run alone exited $?"
mkdir "$work/shared"
"$bin" "${args[@]}" --out "$work/shared" 2> "$work/err1" &
pid1=$!
"$bin" "${args[@]}" --out "$work/shared" 2> "$work/err2" &
pid2=$!
wait $pid1
rc1=$?
wait $pid2
rc2=$?
if [ $rc1 -eq 0 ] && [ $rc2 -eq 2 ]; then
  winner=$pid1 loser_err="$work/err2"
elif [ $rc1 -eq 2 ] && [ $rc2 -eq 0 ]; then
  winner=$pid2 loser_err="$work/err1"
else
  fail "exit codes $rc1 and $rc2, expected one 0 and one 2; stderr: $(cat "$work/err1" "$work/err2")"
fi
grep -qF "output directory $work/shared is in use by another run (pid $winner on " "$loser_err" ||
  fail "the refused run does not name the holder (pid $winner): $(cat "$loser_err")"
cmp -s "$work/alone/timeseries.csv" "$work/shared/timeseries.csv" ||
  fail "timeseries.csv differs from the run alone: $(diff "$work/alone/timeseries.csv" "$work/shared/timeseries.csv" | head -5)"
grep -q '"status": "complete"' "$work/shared/summary.json" || fail "summary.json is not marked complete"
echo "concurrent runs ($(basename "$bin")): one ran (pid $winner), the other was refused with exit 2"
