"""Readers of a solver run's directory (bendcap-axisym, bendcap-3d) and of a harness report."""
import csv
import dataclasses
import json
import os
import re
import tomllib

import numpy as np

# Snapshot files: KIND_tT.csv with T the time at 4 decimals (meridian: axisym; trace_z0 and
# loads_z0: 3D). The .vtu files of the 3D solver are listed, not read (ParaView, VTK read them).
_SNAPSHOT = re.compile(r"^(meridian|trace_z0|loads_z0)_t(-?[0-9.]+)\.csv$")
_VTU = re.compile(r"^capsule_t(-?[0-9.]+)\.vtu$")


def read_csv(path):
    """A bendcap CSV file as {column: numpy array of float} (nan, inf read as such)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty, expected a header line")
    header, body = rows[0], rows[1:]
    for number, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise ValueError(f"{path}:{number}: {len(row)} fields, the header has {len(header)}")
    values = np.array(body, dtype=float).reshape(len(body), len(header))
    return {name: values[:, i] for i, name in enumerate(header)}


@dataclasses.dataclass
class Run:
    """One solver run's outputs."""
    directory: str
    timeseries: dict   # column -> array
    summary: dict      # summary.json
    config: dict       # config.toml
    snapshots: dict    # kind -> {t: {column: array}}, kinds "meridian", "trace_z0", "loads_z0"
    vtu: dict          # t -> path of snapshots/capsule_tT.vtu (3D with output.vtk)

    @property
    def solver(self):
        """ "axisym" or "threed" """
        return self.summary["solver"]

    def shape_at(self, t):
        """The outline in the (x, y)-plane nearest to time t: the axisym meridian mirrored about the
        x-axis, or the 3D z = 0 trace closed; (x, y) arrays, and the snapshot's time."""
        kind = "meridian" if self.solver == "axisym" else "trace_z0"
        times = sorted(self.snapshots.get(kind, {}))
        if not times:
            raise LookupError(f"{self.directory}: no {kind} snapshots")
        nearest = min(times, key=lambda s: abs(s - t))
        shape = self.snapshots[kind][nearest]
        if kind == "meridian":
            x = np.concatenate([shape["x"], shape["x"][::-1]])
            y = np.concatenate([shape["sigma"], -shape["sigma"][::-1]])
        else:
            x = np.append(shape["x"], shape["x"][0])
            y = np.append(shape["y"], shape["y"][0])
        return x, y, nearest


def load_run(directory):
    """Reads timeseries.csv, summary.json, config.toml and the snapshots of a run directory."""
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(directory, "config.toml"), "rb") as f:
        config = tomllib.load(f)
    snapshots, vtu = {}, {}
    snapshot_dir = os.path.join(directory, "snapshots")
    for name in sorted(os.listdir(snapshot_dir)) if os.path.isdir(snapshot_dir) else []:
        if m := _SNAPSHOT.match(name):
            snapshots.setdefault(m.group(1), {})[float(m.group(2))] = read_csv(os.path.join(snapshot_dir, name))
        elif m := _VTU.match(name):
            vtu[float(m.group(1))] = os.path.join(snapshot_dir, name)
    return Run(directory=directory, timeseries=read_csv(os.path.join(directory, "timeseries.csv")),
               summary=summary, config=config, snapshots=snapshots, vtu=vtu)


@dataclasses.dataclass
class Report:
    """A bendcap-validate output directory."""
    directory: str
    results: dict      # results.json: verdict, provenance, checks with metrics and runs
    figures: list      # figures/figures.json: the data behind every figure of the report

    def check(self, name):
        """The results of the check called `name`."""
        for c in self.results["checks"]:
            if c["name"] == name:
                return c
        raise KeyError(f"{self.directory}: no check {name!r}")

    def run(self, check_name, label):
        """The solver run `label` of a check, read with load_run."""
        for r in self.check(check_name)["runs"]:
            if r["label"] == label:
                return load_run(r["dir"])
        raise KeyError(f"{self.directory}: check {check_name!r} has no run {label!r}")


def load_report(directory):
    """Reads results.json and figures/figures.json of a harness output directory."""
    with open(os.path.join(directory, "results.json")) as f:
        results = json.load(f)
    figures_file = os.path.join(directory, "figures", "figures.json")
    figures = []
    if os.path.exists(figures_file):
        with open(figures_file) as f:
            figures = json.load(f)
    return Report(directory=directory, results=results, figures=figures)
