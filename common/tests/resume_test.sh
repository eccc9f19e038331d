#!/usr/bin/env bash
# --resume, the same command line run again (a requeued cluster job): into an empty directory it
# starts; after SIGTERM it continues the checkpoint; after SIGKILL before any checkpoint it starts
# over; on the complete run it exits 0 and changes nothing; another configuration or a directory
# of other files is refused (exit 2); a run that failed a check is not rerun (exit 3). Every
# completed run's timeseries equals that of one uninterrupted run, bit for bit.
#   resume_test.sh BINARY CASE_FILE -- --set OVERRIDES...
set -u
bin="$1" case_file="$2"
shift 2
source "$(dirname "${BASH_SOURCE[0]}")/solver_test_lib.sh"

run=("$bin" "$case_file" "${overrides[@]}" --set time.dt=$dt --set time.t_end=1 --set output.every=$dt
     --set "output.snapshots=[]" --quiet)
"${run[@]}" --out "$work/straight" || fail "the uninterrupted run exited $?"
steps=$(($(wc -l < "$work/straight/timeseries.csv") - 2))

# Starts a --resume run into $1 and sends signal $2 once three whole steps are on disk; returns
# the run's exit code.
signal_after_three_steps() {
  "${run[@]}" --resume --out "$1" 2> "$work/err" &
  local pid=$!
  for _ in $(seq 1 200); do
    [ -f "$1/timeseries.csv" ] && [ "$(wc -l < "$1/timeseries.csv")" -ge 5 ] && break
    sleep 0.05
  done
  kill -s "$2" $pid
  wait $pid
}

signal_after_three_steps "$work/a" TERM
rc=$?
[ $rc -eq 130 ] || fail "the first attempt exited $rc (expected 130 after SIGTERM; a run of $steps steps may be too short): $(cat "$work/err")"
step="$(grep -a -m1 '^step: ' "$work/a/checkpoint.bin" | cut -d' ' -f2)"
"${run[@]}" --resume --out "$work/a" || fail "--resume after SIGTERM exited $?"
cmp -s "$work/a/timeseries.csv" "$work/straight/timeseries.csv" || fail "continued from step $step: timeseries differs"

signal_after_three_steps "$work/b" KILL
[ ! -f "$work/b/checkpoint.bin" ] || fail "a checkpoint before the wall-clock interval"
"${run[@]}" --resume --out "$work/b" || fail "--resume after SIGKILL exited $?"
cmp -s "$work/b/timeseries.csv" "$work/straight/timeseries.csv" || fail "started over after SIGKILL: timeseries differs"

before="$(stat -c %Y "$work/a/timeseries.csv") $(md5sum < "$work/a/summary.json")"
"$bin" "$case_file" "${overrides[@]}" --set time.dt=$dt --set time.t_end=1 --set output.every=$dt \
  --set "output.snapshots=[]" --resume --out "$work/a" > "$work/out" || fail "--resume of a complete run exited $?"
grep -q "holds the complete run" "$work/out" || fail "no word that the run is complete: $(cat "$work/out")"
[ "$before" = "$(stat -c %Y "$work/a/timeseries.csv") $(md5sum < "$work/a/summary.json")" ] || fail "a complete run was touched"

"${run[@]}" --set bending.modulus=0.5 --resume --out "$work/a" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] || fail "another configuration: exit $rc, expected 2"
grep -q "another configuration (bending.modulus = 1.0 there, 0.5 here)" "$work/err" ||
  fail "the message does not name the key: $(cat "$work/err")"

mkdir -p "$work/foreign" && echo data > "$work/foreign/notes.txt"
"${run[@]}" --resume --out "$work/foreign" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] || fail "a directory of other files: exit $rc, expected 2"
grep -q "holds no bendcap run" "$work/err" || fail "no message for a foreign directory: $(cat "$work/err")"
[ "$(cat "$work/foreign/notes.txt")" = data ] || fail "a foreign file was touched"

mkdir -p "$work/failed" && cp "$work/a/config.toml" "$work/failed/" && touch "$work/failed/last_good_checkpoint.bin"
"${run[@]}" --resume --out "$work/failed" 2> "$work/err"
rc=$?
[ $rc -eq 3 ] || fail "a failed run: exit $rc, expected 3"
grep -q "failed a check" "$work/err" || fail "no message for a failed run: $(cat "$work/err")"
echo "resume test ($(basename "$bin")): continued from step $step of $steps and started over after SIGKILL, both bit for bit; complete, other, foreign and failed directories handled"
