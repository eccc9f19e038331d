#!/usr/bin/env bash
# A run gives the same outputs bit for bit on one thread and on two (timeseries.csv, the snapshot
# and the final state in checkpoint.bin): what lets the thread governor (common/thread_governor.hpp)
# change the count from one evaluation to the next. OMP_NUM_THREADS fixes the count of each run.
# Usage: thread_count_test.sh BINARY CASE STEPS [-- OVERRIDES...]
set -euo pipefail
bin="$1" case_file="$2" steps="$3"
shift 3
source "$(dirname "$0")/solver_test_lib.sh"
t_end=$(awk -v k="$steps" -v dt="$dt" 'BEGIN { printf "%.17g", k * dt }')
for threads in 1 2; do
  OMP_NUM_THREADS=$threads "$bin" "$case_file" "${overrides[@]}" --set time.dt="$dt" --set output.every="$dt" \
    --set time.t_end="$t_end" --set "output.snapshots=[$t_end]" --quiet --out "$work/threads$threads" ||
    fail "the run on $threads threads failed"
  grep -q "\"threads\": $threads" "$work/threads$threads/summary.json" || fail "summary.json does not say $threads threads"
done
cmp "$work/threads1/timeseries.csv" "$work/threads2/timeseries.csv" || fail "timeseries.csv differs between 1 and 2 threads"
diff -r "$work/threads1/snapshots" "$work/threads2/snapshots" > /dev/null || fail "the snapshots differ between 1 and 2 threads"
# The checkpoint header carries a checksum of the state.
diff <(grep -a -m1 "^state_fnv1a64" "$work/threads1/checkpoint.bin") <(grep -a -m1 "^state_fnv1a64" "$work/threads2/checkpoint.bin") ||
  fail "the final states differ between 1 and 2 threads"
echo "PASS: $steps steps give the same outputs on 1 and 2 threads"
