#!/usr/bin/env bash
# The shipped study data/studies/capillary-G-kappa.toml (20 runs) at level 2 to kt = 8: every run
# complete, the stationary D_xy rising with G and falling with kappa_hat, the least G on the
# small-deformation theory D = (25/4) G / (1 + 24 kappa_hat) (docs/small_deformation_bending.md)
# within 2 % (measured 0.5-0.7 % at level 2; O(G^3) is 1e-4 of it at G = 0.0125), and the runs up
# to G = 0.05 stationary (D_xy moves < 1e-3 over the last unit of kt; measured <= 6.5e-4).
#   capillary_study_test.sh BENDCAP_VALIDATE STUDY
set -u
validate="$1" study="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$validate" --study "$study" --set-all discretization.level=2 --set-all time.t_end=8.0 \
  --set-all "output.snapshots=[0.0, 8.0]" --jobs 2 --out "$work/s" --quiet > "$work/out" 2>&1 ||
  { echo "FAIL: exit $?: $(cat "$work/out")"; exit 1; }
/usr/bin/python3 - "$work/s/study.csv" << 'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 20 and all(r["status"] == "complete" for r in rows), [(r["run"], r["status"]) for r in rows]
D = {(float(r["G"]), float(r["kappa_hat"])): float(r["D_xy"]) for r in rows}
Gs, ks = sorted({g for g, _ in D}), sorted({k for _, k in D})
for g in Gs:
    assert all(D[g, a] > D[g, b] for a, b in zip(ks, ks[1:])), ("D_xy does not fall with kappa_hat", g)
for k in ks:
    assert all(D[a, k] < D[b, k] for a, b in zip(Gs, Gs[1:])), ("D_xy does not rise with G", k)
worst = 0.0
for k in ks:
    theory = 6.25 * Gs[0] / (1 + 24 * k)
    worst = max(worst, abs(D[Gs[0], k] / theory - 1))
assert worst < 0.02, ("small-deformation theory", worst)
drift = max(float(r["D_xy_drift"]) for r in rows if float(r["G"]) <= 0.05)
assert drift < 1e-3, ("not stationary", drift)
print(f"capillary study: 20 runs, D_xy monotone in G and kappa_hat, G = {Gs[0]} within {worst:.2%} "
      f"of the small-deformation theory, drift <= {drift:.1e} up to G = 0.05")
PY
