"""Read bendcap's outputs into numpy arrays: a solver run's directory and a harness report.

    import bendcap
    run = bendcap.load_run("runs/fig2-3d")
    run.timeseries["D"]            # numpy array, one entry per row of timeseries.csv
    run.summary["status"]          # summary.json as a dict
    run.config["time"]["dt"]       # config.toml (the resolved configuration) as a dict
    run.snapshots["trace_z0"]      # {t: {"x": array, "y": array}}, t from the file names
    report = bendcap.load_report("runs/validation")
    report.results["verdict"]

Standard library, numpy and (for bendcap.plot) matplotlib: Debian's python3-numpy and
python3-matplotlib.
"""
from bendcap.reader import Report, Run, load_report, load_run, read_csv

__all__ = ["Report", "Run", "load_report", "load_run", "read_csv"]
