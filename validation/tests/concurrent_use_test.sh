#!/usr/bin/env bash
# Concurrent use: runs started at once into one directory, and harness invocations started at once
# with one --out (its runs in different directories under it). Exactly one proceeds per directory;
# the others exit 2 naming the holder; every output that completes is intact.
#   concurrent_use_test.sh BENDCAP_VALIDATE BENDCAP_AXISYM SUITE CASE
set -u
validate="$1" axisym="$2" suite="$3" case_file="$4"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
n=4

# starts N copies of COMMAND... at once, the i-th with stderr to $work/$label.i.err; sets rcs.
start_together() {
  local label="$1"
  shift
  local pids=()
  for i in $(seq 1 $n); do
    "$@" > /dev/null 2> "$work/$label.$i.err" &
    pids+=($!)
  done
  rcs=()
  for pid in "${pids[@]}"; do
    wait "$pid"
    rcs+=($?)
  done
}
# exactly one 0 and n - 1 times 2, the refused ones naming the holder.
expect_one_through() {
  local label="$1" zeros=0 twos=0
  for i in $(seq 1 $n); do
    case "${rcs[$((i - 1))]}" in
      0) zeros=$((zeros + 1)) ;;
      2) twos=$((twos + 1))
         grep -q "is in use by another run (pid [0-9]* on " "$work/$label.$i.err" ||
           fail "$label: a refused invocation does not name the holder: $(cat "$work/$label.$i.err")" ;;
    esac
  done
  [ $zeros -eq 1 ] && [ $twos -eq $((n - 1)) ] || fail "$label: exit codes ${rcs[*]}, expected one 0 and $((n - 1)) times 2"
}

# N solver runs into one directory: the winner's outputs are those of a run alone, byte for byte.
args=("$case_file" --set discretization.elements=16 --set time.dt=0.002 --quiet)
"$axisym" "${args[@]}" --out "$work/alone" || fail "the run alone exited $?"
mkdir "$work/shared"
start_together solver "$axisym" "${args[@]}" --out "$work/shared"
expect_one_through solver
cmp -s "$work/alone/timeseries.csv" "$work/shared/timeseries.csv" || fail "solver: timeseries.csv differs from the run alone"
grep -q '"status": "complete"' "$work/shared/summary.json" || fail "solver: summary.json is not marked complete"

# N harness invocations with one --out (each would run two solvers into OUT/runs/*, two at a time):
# one runs, its report says PASS and both its runs are complete.
start_together harness "$validate" --suite "$suite" --out "$work/harness" --jobs 2 --quiet
expect_one_through harness
grep -q '^  "verdict": "pass"' "$work/harness/results.json" || fail "harness: results.json does not say pass"
[ "$(grep -l '"status": "complete"' "$work/harness"/runs/*/summary.json | wc -l)" -eq 2 ] ||
  fail "harness: not both runs complete: $(ls "$work/harness/runs")"
# ... while harness invocations with different outputs all run.
pids=()
for i in 1 2; do
  "$validate" --suite "$suite" --out "$work/own$i" --quiet > /dev/null 2>&1 &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid" || fail "a harness with its own --out exited $?"; done
echo "concurrent use: $n solvers into one directory and $n harnesses into one --out: one each ran, the others exited 2"
