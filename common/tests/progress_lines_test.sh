#!/usr/bin/env bash
# Without a terminal (stderr to a file, as in a batch job's log), --progress-every SECONDS prints a
# progress line of its own that often; --quiet prints none; 0 prints none.
#   progress_lines_test.sh BINARY CASE_FILE -- --set OVERRIDES...
set -u
bin="$1" case_file="$2"
shift 2
source "$(dirname "${BASH_SOURCE[0]}")/solver_test_lib.sh"

run=("$bin" "$case_file" "${overrides[@]}" --set time.dt=$dt --set time.t_end=0.25 --set "output.snapshots=[]")
"${run[@]}" --out "$work/often" --progress-every 0.001 > /dev/null 2> "$work/often.err" || fail "exit $?"
lines=$(grep -c '^  t = .* step [0-9]* / 256 .* ETA ' "$work/often.err")
[ "$lines" -ge 2 ] || fail "expected progress lines, got: $(cat "$work/often.err")"
grep -q $'\r' "$work/often.err" && fail "carriage returns in a log"
"${run[@]}" --out "$work/quiet" --progress-every 0.001 --quiet 2> "$work/quiet.err" || fail "exit $?"
[ ! -s "$work/quiet.err" ] || fail "--quiet printed: $(cat "$work/quiet.err")"
"${run[@]}" --out "$work/none" --progress-every 0 > /dev/null 2> "$work/none.err" || fail "exit $?"
[ ! -s "$work/none.err" ] || fail "--progress-every 0 printed: $(cat "$work/none.err")"
echo "progress lines: $lines lines in a log with --progress-every 0.001; none with --quiet or 0"
