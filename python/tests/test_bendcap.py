"""Tests of the Python reader and plots (python/bendcap) on outputs made here by the project's own
binaries: a short axisymmetric run, a short 3D run and a harness run.

    BENDCAP_BIN=build/bin BENDCAP_SOURCE=. /usr/bin/python3 python/tests/test_bendcap.py
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bendcap  # noqa: E402
from bendcap.plot import plot_runs  # noqa: E402

BIN = os.environ.get("BENDCAP_BIN", "build/bin")
SOURCE = os.environ.get("BENDCAP_SOURCE", ".")
SNAPSHOTS = [0.0, 0.01, 0.02]


def solve(binary, case, out, *sets):
    args = [os.path.join(BIN, binary), os.path.join(SOURCE, "data", "cases", case), "--out", out, "--quiet",
            "--set", "time.t_end=0.02", "--set", "time.dt=0.005", "--set", "output.every=0.005",
            "--set", "output.snapshots=[" + ", ".join(map(str, SNAPSHOTS)) + "]"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True)
    return out


class ReaderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="bendcap_python_test_")
        cls.axisym = bendcap.load_run(solve("bendcap-axisym", "axisym/fig2_spheroid.toml", os.path.join(cls.work, "a"),
                                            "discretization.elements=16"))
        cls.threed = bendcap.load_run(solve("bendcap-3d", "threed/fig2_spheroid.toml", os.path.join(cls.work, "b"),
                                            "discretization.level=1"))
        report_dir = os.path.join(cls.work, "report")
        subprocess.run([os.path.join(BIN, "bendcap-validate"), "--suite",
                        os.path.join(SOURCE, "validation", "tests", "two_runs.toml"), "--out", report_dir, "--quiet"],
                       check=True, stdout=subprocess.DEVNULL)
        cls.report = bendcap.load_report(report_dir)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work)

    def test_timeseries_has_the_rows_and_columns_written(self):
        for run in (self.axisym, self.threed):
            self.assertEqual(list(run.timeseries)[:6], ["t", "volume", "area", "a", "b", "D"])
            np.testing.assert_allclose(run.timeseries["t"], [0.0, 0.005, 0.01, 0.015, 0.02], rtol=0, atol=1e-15)
            self.assertTrue(np.all(np.isfinite(run.timeseries["D"])))
        self.assertIn("D_xy", self.threed.timeseries)  # the 3D solver's own columns come along

    def test_summary_and_config_are_the_runs(self):
        self.assertEqual(self.axisym.solver, "axisym")
        self.assertEqual(self.threed.solver, "threed")
        for run in (self.axisym, self.threed):
            self.assertEqual(run.summary["status"], "complete")
            self.assertEqual(run.config["time"]["dt"], 0.005)
            # The last row of the time series is the summary's final state.
            self.assertAlmostEqual(run.timeseries["D"][-1], run.summary["final"]["D"], places=12)
        self.assertEqual(self.threed.config["discretization"]["level"], 1)

    def test_snapshots_of_both_solvers_by_time(self):
        self.assertEqual(sorted(self.axisym.snapshots["meridian"]), SNAPSHOTS)
        self.assertEqual(sorted(self.threed.snapshots["trace_z0"]), SNAPSHOTS)
        self.assertEqual(sorted(self.threed.snapshots["loads_z0"]), SNAPSHOTS)
        self.assertEqual(sorted(self.threed.vtu), SNAPSHOTS)
        meridian = self.axisym.snapshots["meridian"][0.0]
        self.assertEqual(len(meridian["x"]), 17)  # 16 elements, 17 markers
        self.assertAlmostEqual(meridian["sigma"][0], 0.0, places=12)  # from pole to pole
        # Both outlines of the initial 1:2:2 spheroid reach x = +-a(0) of the time series.
        for run in (self.axisym, self.threed):
            x, y, t = run.shape_at(0.0)
            self.assertEqual(t, 0.0)
            self.assertAlmostEqual(x.max(), run.timeseries["a"][0], places=6)
            self.assertTrue(np.all(np.isfinite(y)))

    def test_report_results_and_its_runs(self):
        self.assertEqual(self.report.results["verdict"], "pass")
        self.assertIn("git_commit", self.report.results["provenance"])
        check = self.report.check("selftest-two-runs")
        self.assertEqual([m["verdict"] for m in check["metrics"]], ["pass", "pass"])
        run = self.report.run("selftest-two-runs", "lambda5")
        self.assertEqual(run.config["fluid"]["viscosity_ratio"], 5.0)
        self.assertTrue(self.report.figures)
        with self.assertRaises(KeyError):
            self.report.check("no-such-check")

    def test_plot_draws_both_solvers(self):
        out = os.path.join(self.work, "both.png")
        self.assertEqual(plot_runs([self.axisym, self.threed], out, "relaxation"), out)
        with open(out, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_a_ragged_csv_is_refused(self):
        path = os.path.join(self.work, "ragged.csv")
        with open(path, "w") as f:
            f.write("t,a\n0,1\n0.5\n")
        with self.assertRaisesRegex(ValueError, "ragged.csv:3: 1 fields, the header has 2"):
            bendcap.read_csv(path)


if __name__ == "__main__":
    unittest.main()
