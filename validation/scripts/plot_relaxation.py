#!/usr/bin/env python3
"""Plots runs of bendcap-axisym and bendcap-3d: a(t), b(t), D(t) overlaid and the shapes (axisym
meridian mirrored, 3D z = 0 trace), into FIRST_RUN_DIR/relaxation.png or --out. The same as
`python3 -m bendcap.plot` with python/ on the path (python/bendcap/plot.py).

Usage: plot_relaxation.py RUN_DIR [RUN_DIR ...] [--out FILE.png] [--title TEXT]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from bendcap.plot import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
