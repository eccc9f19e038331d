#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs the paired figure-2(a) relaxation of the
# 1:2:2 oblate spheroid under bending alone with both solvers (check fig2-spheroid of the quick
# validation suite): prints a, b, D of axisym and 3D at t = 0.25, 0.5, 0.75 with their
# discrepancy, and the path of the report (figures: histories and shapes overlaid).
# The 3D level is the `level3d` setting in data/suites/quick.toml (3; DEMO_LEVEL=2 overrides it).
# The runs use all cores (OMP_NUM_THREADS overrides it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"

out="${DEMO_OUT:-$root/runs/demo-fig2-spheroid}"
level_args=()
if [ -n "${DEMO_LEVEL:-}" ]; then level_args=(--var "level3d=$DEMO_LEVEL"); fi
echo
echo "== bendcap demo: figure 2(a), 1:2:2 oblate spheroid relaxing under bending alone, axisym vs 3D =="
threads="${OMP_NUM_THREADS:-$(nproc 2>/dev/null || echo 1)}"
echo "   (time in mu a_eq^3 / kappa_B; 3D at level ${DEMO_LEVEL:-$(sed -n 's/^level3d *= *\([0-9]*\).*/\1/p' "$root/data/suites/quick.toml")}, $threads threads: about 30 s on 2 cores)"
status=0
OMP_NUM_THREADS="$threads" "$root/build/bin/bendcap-validate" --suite fig2-spheroid --out "$out" --tables "${level_args[@]}" || status=$?
echo
echo "report:  $out/report.html  (also report.md, results.json; raw runs under $out/runs/)"
exit "$status"
