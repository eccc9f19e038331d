#!/usr/bin/env bash
# Regenerates docs/validation.md from the harness: runs the given suites (default: quick) with
# bendcap-validate into runs/validation-docs and copies the run's validation.md to docs/.
#   ./scripts/validation_docs.sh                       (the quick suite, a few minutes)
#   ./scripts/validation_docs.sh quick spectral-stability paper-fig3   (hours on 2 cores)
# The page is written only when every check passes; a failing run leaves docs/ as it was.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
suites=("$@")
[ ${#suites[@]} -gt 0 ] || suites=(quick)
args=()
for s in "${suites[@]}"; do args+=(--suite "$s"); done
out="$root/runs/validation-docs"
"${BUILD_DIR:-$root/build}/bin/bendcap-validate" "${args[@]}" --jobs "$(nproc 2>/dev/null || echo 2)" --out "$out" --quiet
cp "$out/validation.md" "$root/docs/validation.md"
echo "docs/validation.md written from $out"
