"""The deposit of a granular collapse measured as tests/data/granularCollapse_Bui2008.md asks
(shared by tutorials/granularCollapse2D/plot.py and benchmarks/granularCollapse2D.py; the
validation test GranularCollapseTest.cpp computes the same in C++).

thickness: in columns 2 dx wide from the wall x = 0, the highest soil particle + dx/2 above the
floor y = 0 (0 in an empty column). toe(h): scanning from the wall, the first column thinner than
h; the toe is interpolated linearly between its centre and the centre of the column before it.
rms: the thickness interpolated linearly between column centres at the experiment's points
(the first column's value before its centre, 0 beyond the last column), against the experiment.
"""
import numpy as np


def thickness(x, y, dx):
    """Column centres and thicknesses (columns 2 dx wide from x = 0, one empty column after the
    last particle)."""
    width = 2 * dx
    n = int(np.floor(x.max() / width)) + 2
    k = np.clip(np.floor(x / width).astype(int), 0, n - 1)
    top = np.zeros(n)
    np.maximum.at(top, k, y + 0.5 * dx)
    return (np.arange(n) + 0.5) * width, top


def toe(centres, top, h):
    """Where the thickness first falls below h [m] (0 if the first column is already thinner)."""
    b = int(np.argmax(top < h))
    if b == 0:
        return 0.0
    return centres[b - 1] + (top[b - 1] - h) / (top[b - 1] - top[b]) * (centres[b] - centres[b - 1])


def rms(centres, top, x_exp, h_exp):
    """RMS of the simulated minus the experimental thickness at the experiment's points [m]."""
    h_sim = np.interp(x_exp, centres, top, left=top[0], right=0.0)
    return float(np.sqrt(np.mean((h_sim - h_exp) ** 2)))


def read_surface(path):
    """The experiment's surface (x, h) [m] from its CSV: comment lines (#), a header "x,h", rows."""
    with open(path) as f:
        rows = [line.split(",") for line in f if line.strip() and not line.startswith(("#", "x"))]
    xh = np.array(rows, dtype=float)
    return xh[:, 0], xh[:, 1]
