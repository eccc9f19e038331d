"""Figures of solver runs, both solvers alike: a(t), b(t), D(t) overlaid and the shapes in the
(x, y)-plane (axisym meridian mirrored, 3D z = 0 trace).

    python3 -m bendcap.plot RUN_DIR [RUN_DIR ...] [--out FILE.png] [--title TEXT]

writes FILE.png (default: FIRST_RUN_DIR/relaxation.png) and prints its path.
"""
import argparse
import os
import sys

from bendcap.reader import load_run


def plot_runs(runs, out, title=""):
    """Draws the histories and the snapshot shapes of `runs` (bendcap.Run) into the PNG `out`."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (history, shapes) = plt.subplots(1, 2, figsize=(12, 4.8))
    styles = ["-", "--", "-.", ":"]
    for i, run in enumerate(runs):
        name = f"{run.solver} ({os.path.basename(os.path.normpath(run.directory))})"
        for quantity, color in (("a", "C0"), ("b", "C1"), ("D", "C2")):
            history.plot(run.timeseries["t"], run.timeseries[quantity], styles[i % 4], color=color,
                         label=f"{quantity}: {name}")
        kind = "meridian" if run.solver == "axisym" else "trace_z0"
        for j, t in enumerate(sorted(run.snapshots.get(kind, {}))):
            x, y, _ = run.shape_at(t)
            shapes.plot(x, y, styles[i % 4], color=f"C{j % 10}", label=f"t = {t:g}: {name}")
    history.set_xlabel("t")
    history.set_ylabel("a, b (half extents), D = |a - b| / (a + b)")
    history.grid(alpha=0.3)
    history.legend(fontsize=7)
    shapes.set_aspect("equal")
    shapes.set_xlabel("x")
    shapes.set_ylabel("y")
    shapes.grid(alpha=0.3)
    shapes.legend(fontsize=7)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dirs", nargs="+", metavar="RUN_DIR")
    parser.add_argument("--out", help="the PNG to write (default: FIRST_RUN_DIR/relaxation.png)")
    parser.add_argument("--title", default="")
    args = parser.parse_args(argv)
    runs = [load_run(d) for d in args.run_dirs]
    print(plot_runs(runs, args.out or os.path.join(args.run_dirs[0], "relaxation.png"), args.title))
    return 0


if __name__ == "__main__":
    sys.exit(main())
