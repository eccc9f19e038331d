#!/usr/bin/env python3
"""Plots a relaxation run of bendcap-axisym (or bendcap-3d): a(t), b(t), D(t) from
timeseries.csv and the meridian snapshots, into RUN_DIR/relaxation.png.

Usage: plot_relaxation.py RUN_DIR [--title TEXT]
"""
import argparse
import csv
import glob
import os
import sys


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_relaxation.py: matplotlib is not installed (apt-get install python3-matplotlib)", file=sys.stderr)
        return 1
    series = read_csv(os.path.join(args.run_dir, "timeseries.csv"))
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    left.plot(series["t"], series["a"], label="a (half extent along x)")
    left.plot(series["t"], series["b"], label="b (max distance from the x-axis)")
    left.plot(series["t"], series["D"], label="D = |a - b| / (a + b)")
    left.set_xlabel("t")
    left.grid(alpha=0.3)
    left.legend()
    for path in sorted(glob.glob(os.path.join(args.run_dir, "snapshots", "meridian_t*.csv"))):
        shape = read_csv(path)
        label = "t = " + os.path.basename(path)[len("meridian_t"):-len(".csv")]
        line, = right.plot(shape["x"], shape["sigma"], label=label)
        right.plot(shape["x"], [-s for s in shape["sigma"]], color=line.get_color())
    right.set_aspect("equal")
    right.set_xlabel("x")
    right.set_ylabel("sigma (mirrored)")
    right.grid(alpha=0.3)
    right.legend(fontsize=8)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    out = os.path.join(args.run_dir, "relaxation.png")
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
