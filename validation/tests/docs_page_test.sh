#!/usr/bin/env bash
# validation.md, the page scripts/validation_docs.sh copies to docs/: the summary and every check,
# nothing that depends on the machine or the run (wall times, the output path, figure links).
#   docs_page_test.sh BENDCAP_VALIDATE SUITE
set -u
validate="$1" suite="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

out="$work/out"
"$validate" --suite "$suite" --out "$out" --quiet > /dev/null 2> "$work/err" || fail "exit $?: $(cat "$work/err")"
page="$out/validation.md"
[ -s "$page" ] || fail "no $page"
grep -q '^# Validation results' "$page" || fail "no title"
grep -q '^## Summary' "$page" || fail "no summary"
grep -q 'checks pass\.\*\*' "$page" || fail "no verdict line"
checks=$(grep -c '^## ' "$out/report.md")
[ "$(grep -c '^## ' "$page")" -eq "$checks" ] || fail "validation.md has not the sections of report.md"
grep -q "$work" "$page" && fail "the output path appears in the page"
grep -qi 'wall time\|figures/' "$page" && fail "wall times or figure links in the page"
echo "validation.md: $((checks - 1)) checks, no paths, wall times or figures"
