#!/usr/bin/env python3
"""Round impinging jet excavation (3D): the crater against time, and its axisymmetry.

Runs tfsphScourProfile on this case (the soil surface per write time in rings 2 dx wide about
the jet's vertical axis through (0, 0)) and plots postProcessing/scour.png: the radial profiles
at the write times, the depth at the axis, eps_m and the dune crest against time (the depths as
measured and by erosion alone: the soil that left the initial bed, not the bed's settlement or
flow in place), the dimensionless profiles eps/eps_m against r/r_d (the seed paper's Fig. 8) and
the erosion budget (eroded, deposited, settlement, suspended, in m^3) against time. The
axisymmetry is measured on the last write time's soil (tfsphToCsv): the bed's surface in three
sectors of the half tank (0-60, 60-120, 120-180 degrees about the axis from +x), within 4 dx of
the axis.

Reference: impingingJet2D's crater (the seed paper's Figs. 14-16) about a round jet: deepest at
the axis, a dune ring around it, the same in every direction. Metric and tolerance: at the last
write time the crater is deepest within two rings of the axis, at least dx deep, deeper than at
half the run, with a crest at least 0.1 dx above the initial level beyond it; the depth within 4
dx of the axis differs between the sectors by at most 0.35 of its mean; the erosion budget
closes within 2 % of the bed. Exit status 1 if one fails.
"""
import math
import os
import subprocess
import sys

import numpy as np

try:  # tutorials/common, on PYTHONPATH once etc/tfsphSetup.sh is sourced (TFSPH_PYTHON)
    from scourPlot import (budget_check, crater_checks, dimensionless, plot, plot_each,
                           read_profiles, read_scour, report, snapshot_times)
    from tfsphCase import app, case_from_args, number, write_times
except ModuleNotFoundError:
    sys.exit("plot.py: the tfsph Python helpers (tfsphCase) are not on PYTHONPATH: source "
             "etc/tfsphSetup.sh of the tfsph source tree, or <prefix>/share/tfsph/etc/tfsphSetup.sh")

RADIUS = 0.15  # [m] the tank's inner radius


def sector_depths(case, pp, dx, t_first, t_last):
    """The depth within 4 dx of the axis in each 60-degree sector: the bed's top (the
    highest soil particle + dx/2) at the first write time minus at the last."""
    tops = []
    for t in (t_first, t_last):
        out = os.path.join(pp, f"soil_{t:g}.csv")
        subprocess.run([app("tfsphToCsv", case), "-case", case, "--block", "soil", "--time",
                        repr(t), "--output", out], check=True, stdout=subprocess.DEVNULL)
        d = np.genfromtxt(out, delimiter=",", names=True)
        r = np.hypot(d["x"], d["y"])
        angle = np.degrees(np.arctan2(d["y"], d["x"])) % 360.0
        top = []
        for k in range(3):
            inside = (r < 4 * dx) & (angle >= 60 * k) & (angle < 60 * (k + 1))
            top.append(float(d["z"][inside].max()) + 0.5 * dx if inside.any() else 0.0)
        tops.append(np.array(top))
    return tops[0] - tops[1]


def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))
    dx = number(open(os.path.join(case, "constant/geometry")).read(), "particleSpacing")
    subprocess.run([app("tfsphScourProfile", case), "--case", case, "--quiet", "--axis", "0",
                    "0", "--to", repr(RADIUS)], check=True)
    scour, profiles = read_scour(pp), read_profiles(pp)
    plot_each(pp, profiles, name, xlabel="r [m]")
    plot(os.path.join(pp, "scour.png"),
         f"{name}: round impinging jet, V_j 1 m/s, D_j 0.04 m, H_j 0.1 m (dx {dx:g} m)",
         profiles, scour, 0.0, dimensionless(profiles, 0.0, snapshot_times(profiles)),
         xlabel="r [m]", volume="m$^3$")
    soil_times = write_times(case, "soil")
    sectors = sector_depths(case, pp, dx, soil_times[0], soil_times[-1])
    spread = (sectors.max() - sectors.min()) / sectors.mean() if sectors.mean() > 0 else math.inf
    checks = crater_checks(scour, dx, 0.0, "r") + [
        ("axisymmetric", spread <= 0.35,
         "depth near the axis by sector " + ", ".join(f"{1e3 * s:.1f}" for s in sectors)
         + f" mm (spread {spread:.2f} of the mean)"),
        budget_check(scour),
    ]
    return report(f"{name}: {len(scour)} write times to t = {scour[-1]['t']:g} s", checks, pp)

if __name__ == "__main__":
    sys.exit(main())
