#!/usr/bin/env bash
# Bad suite files (data/cases/bad/suites/*.toml, each with a '# expect: TEXT' header) and bad
# harness invocations: bendcap-validate must exit 2 with the expected text before any solver
# starts, and write nothing, inside --out or beside it.
#   bad_suites_test.sh BENDCAP_VALIDATE BAD_SUITES_DIR
set -u
bin="$1" bad_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
passed=0 failed=0 n=0
# expect TEXT ARGS...: runs the harness with ARGS and --out WORK/N/out; checks exit 2, the text on
# stderr and that WORK/N stays empty.
expect() {
  local text="$1"
  shift
  n=$((n + 1))
  mkdir "$work/$n"
  "$bin" "$@" --out "$work/$n/out" --quiet > "$work/$n.out" 2> "$work/$n.err"
  local rc=$?
  if [ $rc -eq 2 ] && grep -qF -- "$text" "$work/$n.err" && [ -z "$(ls -A "$work/$n")" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: bendcap-validate $* -> exit $rc (expected 2), stderr: $(head -3 "$work/$n.err") (expected text: $text)," \
         "written: $(cd "$work/$n" && find . -mindepth 1 | head -5)"
  fi
}

corpus=0
for bad in "$bad_dir"/*.toml; do
  corpus=$((corpus + 1))
  expect "$(sed -n 's/^# expect: //p' "$bad")" --suite "$bad"
done
[ $corpus -gt 0 ] || { echo "FAIL: no bad suite files in $bad_dir"; exit 1; }

# --var must name a [vars] value of a selected suite.
expect "--var levle3d=2: no selected suite defines levle3d under [vars]" --suite quick --var levle3d=2
expect "--var level3d=2: no selected suite defines level3d" --suite paper-fig5 --var level3d=2

echo "bendcap-validate bad suites: $passed passed, $failed failed"
[ $failed -eq 0 ]
