#!/usr/bin/env python3
"""Draws the figures of a bendcap-validate report.

Usage: plot_figures.py FIGURES_JSON

FIGURES_JSON (written by bendcap-validate) is a list of figures
  {file, caption, panels: [{title, xlabel, ylabel, log_y, equal_aspect, integer_x,
                            series: [{label, x, y, style, color}]}]}
Each figure is drawn as a row of panels (at most 3 per row) into FILE beside FIGURES_JSON.
Needs matplotlib (Debian: python3-matplotlib; run with /usr/bin/python3).
"""
import json
import math
import os
import sys


def draw_panel(ax, panel, colors):
    for s in panel["series"]:
        x = [v if v is not None else math.nan for v in s["x"]]
        y = [v if v is not None else math.nan for v in s["y"]]
        if panel.get("log_y"):
            y = [v if v > 0 else math.nan for v in y]
        color = colors[s["color"] % len(colors)] if s.get("color", -1) >= 0 else None
        style = s.get("style", "-")
        marker_only = style in ("o", "s", "^", "x", "+", ".")
        kwargs = dict(label=s["label"], color=color)
        if marker_only:
            kwargs.update(markersize=4, linestyle="none", marker=style)
            ax.plot(x, y, **kwargs)
        else:
            ax.plot(x, y, style, linewidth=1.4, markersize=4, **kwargs)
    if panel.get("log_y"):
        ax.set_yscale("log")
    if panel.get("integer_x"):
        from matplotlib.ticker import MaxNLocator
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    if panel.get("equal_aspect"):
        ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(panel.get("title", ""), fontsize=10)
    ax.set_xlabel(panel.get("xlabel", ""))
    ax.set_ylabel(panel.get("ylabel", ""))
    ax.grid(alpha=0.3)
    if panel["series"]:
        ax.legend(fontsize=7, loc="best")


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_figures.py: matplotlib is not installed (apt-get install python3-matplotlib; "
              "use /usr/bin/python3)", file=sys.stderr)
        return 1
    path = sys.argv[1]
    with open(path) as f:
        figures = json.load(f)
    out_dir = os.path.dirname(os.path.abspath(path))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    colors[9] = "#000000"  # index 9: theory, published and golden data in black
    for fig_spec in figures:
        panels = fig_spec["panels"]
        if not panels:
            continue
        cols = min(3, len(panels))
        rows = (len(panels) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.9 * rows), squeeze=False)
        for i, panel in enumerate(panels):
            draw_panel(axes[i // cols][i % cols], panel, colors)
        for j in range(len(panels), rows * cols):
            axes[j // cols][j % cols].axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, fig_spec["file"]), dpi=90)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
