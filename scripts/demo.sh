#!/usr/bin/env bash
# Installs what is missing, builds Release, runs the figure-2(a) relaxation of the 1:2:2 oblate
# spheroid with the axisymmetric solver, and prints a(t), b(t), D(t) at the paper's times.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"

out="${DEMO_OUT:-$root/runs/demo-fig2-spheroid}"
case_file="$root/data/cases/axisym/fig2_spheroid.toml"
echo
echo "== bendcap demo: figure 2(a), 1:2:2 oblate spheroid relaxing under bending alone (axisym) =="
"$root/build/bin/bendcap-axisym" "$case_file" --out "$out" --overwrite
echo
echo "  t       a          b          D"
awk -F, 'NR > 1 { for (i = 1; i <= n; ++i) if ($1 > want[i] - 1e-9 && $1 < want[i] + 1e-9) printf "  %-6.2f  %.6f   %.6f   %.6f\n", $1, $4, $5, $6 }
         BEGIN { n = split("0 0.25 0.5 0.74", want, " ") }' "$out/timeseries.csv"
echo
python="$(command -v /usr/bin/python3 || command -v python3)"  # Debian's python3 has python3-matplotlib
"$python" "$root/validation/scripts/plot_relaxation.py" "$out" --title "Figure 2(a): 1:2:2 spheroid, bending only (bendcap-axisym)" >/dev/null \
  && echo "plot:    $out/relaxation.png"
echo "report:  $out/summary.json, $out/timeseries.csv, $out/snapshots/"
