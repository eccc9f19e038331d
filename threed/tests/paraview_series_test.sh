#!/usr/bin/env bash
# A 3D run's snapshots form a ParaView time series: a short run (level 1: 66 nodes, 32 elements)
# with three snapshots, then paraview_series_check.py reads snapshots/capsule.pvd with VTK's own
# reader. Skipped (exit 77) where VTK's Python module is missing; the scripts install it.
#   paraview_series_test.sh BENDCAP_3D CASE_FILE
set -u
bin="$1" case_file="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$bin" "$case_file" --set discretization.level=1 --set time.dt=0.025 --set time.t_end=0.1 \
  --set "output.snapshots=[0.025, 0.05, 0.1]" --out "$work/run" --quiet || { echo "FAIL: the run exited $?"; exit 1; }
/usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/paraview_series_check.py" "$work/run/snapshots" 66 32 0.025 0.05 0.1
