#!/usr/bin/env bash
# The figure step of the report runs without a shell: an output path with a quote and a space gets
# its figures; a figure step that fails is said in the report and makes the harness exit 1.
#   figure_step_test.sh BENDCAP_VALIDATE SUITE
set -u
validate="$1" suite="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

out="$work/it's a \"validation\" run"
"$validate" --suite "$suite" --out "$out" --quiet > /dev/null 2> "$work/err" || fail "exit $? with --out $out: $(cat "$work/err")"
ls "$out"/figures/*.png > /dev/null 2>&1 || fail "no figures under $out/figures: $(cat "$out/figures/plot.log")"
grep -q 'src="data:image/png;base64,' "$out/report.html" || fail "report.html embeds no figure"

"$validate" --suite "$suite" --out "$work/broken" --python /bin/false --quiet > /dev/null 2> "$work/err"
rc=$?
[ $rc -eq 1 ] || fail "a failed figure step exited $rc, expected 1"
grep -q "error: the figures could not be drawn (/bin/false" "$work/err" || fail "no message on stderr: $(cat "$work/err")"
grep -q "the figures could not be drawn" "$work/broken/report.md" || fail "report.md does not say the figures are missing"
echo "figure step: figures drawn under a path with a quote and a space; a failed figure step exits 1 and is reported"
