#!/usr/bin/env bash
# A study (--study) runs every combination into readable folders and writes one table; a study
# interrupted midway (SIGTERM to the harness and its runs) and started again keeps the complete
# runs, continues the interrupted one from its checkpoint and gives the table of an uninterrupted
# study (wall times aside); started once more, it runs nothing.
#   study_test.sh BENDCAP_VALIDATE STUDY
set -u
validate="$1" study="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# study.csv without its last column (wall_seconds)
table() { sed 's/,[^,]*$//' "$1/study.csv"; }

"$validate" --study "$study" --out "$work/a" --quiet > "$work/a.out" 2>&1 || fail "exit $?: $(cat "$work/a.out")"
[ "$(head -1 "$work/a/study.csv")" = "run,G,kappa_hat,status,t,D_xy,theta_xy,D_xy_drift,max_volume_change,wall_seconds" ] ||
  fail "header of study.csv: $(head -1 "$work/a/study.csv")"
[ "$(grep -c ',complete,4,' "$work/a/study.csv")" = 4 ] || fail "not 4 complete runs to t = 4: $(cat "$work/a/study.csv")"
for run in G0.05-kappa_hat0.0 G0.05-kappa_hat0.02 G0.2-kappa_hat0.0 G0.2-kappa_hat0.02; do
  [ -f "$work/a/runs/$run/timeseries.csv" ] || fail "no run folder $run"
done
/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert len(j['runs']) == 4 and j['runs'][3]['parameters'] == {'G': 0.2, 'kappa_hat': 0.02}, j['runs'][3]" \
  "$work/a/study.json" || fail "study.json"
ls "$work/a/figures/"*_0.png "$work/a/figures/"*_1.png > /dev/null || fail "no figures against G and kappa_hat"
grep -q '^| G0.2-kappa_hat0.02 | 0.2 | 0.02 | complete |' "$work/a/report.md" || fail "report.md has no row of the last run"

# Interrupted while its second run goes on: the first is complete, the second has a checkpoint.
setsid "$validate" --study "$study" --out "$work/b" --quiet > "$work/b.out" 2>&1 &
harness=$!
second="$work/b/runs/G0.05-kappa_hat0.02"
for _ in $(seq 1200); do  # a few rows into the second run
  [ "$(cat "$second/timeseries.csv" 2> /dev/null | wc -l)" -ge 4 ] && break
  sleep 0.05
done
[ -s "$second/timeseries.csv" ] || fail "the second run did not start"
kill -TERM -- "-$harness"
wait "$harness"
for _ in $(seq 200); do  # the solver writes its checkpoint, then exits
  grep -q '"status": "interrupted"' "$second/summary.json" 2> /dev/null && break
  sleep 0.05
done
grep -q "interrupted" "$second.log" || fail "the second run was not interrupted: $(cat "$work/b/runs/G0.05-kappa_hat0.02.log")"
touch "$work/before-second-start"
"$validate" --study "$study" --out "$work/b" --quiet > "$work/b2.out" 2>&1 || fail "restarted study: exit $?: $(cat "$work/b2.out")"
[ "$(table "$work/a")" = "$(table "$work/b")" ] || fail "interrupted and continued study differs from an uninterrupted one:
$(diff <(table "$work/a") <(table "$work/b"))"
[ -z "$(find "$work/b/runs/G0.05-kappa_hat0.0" -newer "$work/before-second-start")" ] || fail "the complete run was run again"

# Once more: every run complete, nothing rerun, the same table.
touch "$work/before-third-start"
"$validate" --study "$study" --out "$work/b" --quiet > "$work/b3.out" 2>&1 || fail "third start: exit $?"
[ -z "$(find "$work/b/runs" -mindepth 2 -newer "$work/before-third-start")" ] || fail "runs were repeated: $(find "$work/b/runs" -mindepth 2 -newer "$work/before-third-start")"
[ "$(table "$work/a")" = "$(table "$work/b")" ] || fail "the table changed on a third start"
echo "study: 4 runs tabled; interrupted, continued and equal to an uninterrupted study; complete runs never rerun"
