#!/usr/bin/env python3
"""Plane impinging jet excavation: the crater against time.

Runs tfsphScourProfile on this case (the soil surface per write time, columns 2 dx wide along x
from the jet's axis at x = 0, the mirror plane) and plots postProcessing/scour.png: the soil
surface at the write times, the depth at the axis, the largest depth eps_m and the dune crest
against time (the depths as measured and by erosion alone: the soil that left the initial bed,
not the bed's settlement or flow in place), the dimensionless profiles eps/eps_m against x/x_d
(the seed paper's Fig. 8) and the erosion budget (eroded, deposited, settlement, suspended)
against time.

Reference: the seed paper's Figs. 14-16 (V_j = 0.74 m/s, D_j = 0.02 m, H_j = 0.1 m, loose soil):
the jet digs a crater under its axis that deepens fast during the first seconds, with a dune on
either side. Metric and tolerance: at the last write time the crater is deepest at the axis
(within two columns), at least one particle spacing deep, deeper than at half the run, and a
dune stands beyond it (crest at least 0.1 dx above the initial level, farther from the axis than
the deepest point); the erosion budget closes within 2 % of the bed. Exit status 1 if one
fails.
"""
import os
import sys

try:  # tutorials/common, on PYTHONPATH once etc/tfsphSetup.sh is sourced (TFSPH_PYTHON)
    from scourPlot import (budget_check, crater_checks, dimensionless, plot, plot_each,
                           read_profiles, read_scour, report, run_scour_profile, snapshot_times)
    from tfsphCase import case_from_args, number
except ModuleNotFoundError:
    sys.exit("plot.py: the tfsph Python helpers (tfsphCase) are not on PYTHONPATH: source "
             "etc/tfsphSetup.sh of the tfsph source tree, or <prefix>/share/tfsph/etc/tfsphSetup.sh")

AXIS, END = 0.0, 0.3  # [m] the jet's axis (the mirror plane) and the tank's right wall


def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))
    dx = number(open(os.path.join(case, "constant/geometry")).read(), "particleSpacing")
    run_scour_profile(case, AXIS, AXIS, END)
    scour, profiles = read_scour(pp), read_profiles(pp)
    shapes = dimensionless(profiles, AXIS, snapshot_times(profiles))
    plot_each(pp, profiles, name, xlabel="x [m]")
    plot(os.path.join(pp, "scour.png"),
         f"{name}: plane impinging jet, V_j 0.74 m/s, D_j 0.02 m, H_j 0.1 m (dx {dx:g} m)",
         profiles, scour, AXIS, shapes)
    last = scour[-1]
    return report(f"{name}: {len(scour)} write times to t = {last['t']:g} s; crater width at the "
                  f"initial level {1e3 * last['width']:.0f} mm (whole crater)",
                  crater_checks(scour, dx, AXIS) + [budget_check(scour)], pp)

if __name__ == "__main__":
    sys.exit(main())
