#!/usr/bin/env python3
"""Hydrostatic tank: pressure against depth at the last write time, against p = rho g (H - y).

Exports the water at the last write time with tfsphToCsv (postProcessing/water_last.csv), compares
the particle pressure with rho0 |g| (H - y) and writes postProcessing/pressureProfile.csv (per
particle), postProcessing/pressureLayers.csv (layer means) and postProcessing/pressure.png.

Metric (tests/data/hydrostatic.md): error e = (p - rho g (H - y)) / (rho g H) over the
particles farther than 2h from the walls (side walls and floor) and more than h below the free
surface, h = hdx * dx from the dictionaries. Tolerance: L2 = sqrt(mean e^2) <= 1 %, max |e| <= 3 %.
Exit status 1 if either fails.
"""
import os
import subprocess
import sys

import numpy as np

try:  # tutorials/common, on PYTHONPATH once etc/tfsphSetup.sh is sourced (TFSPH_PYTHON)
    from tfsphCase import app, case_from_args, number, vector, write_times
except ModuleNotFoundError:
    sys.exit("plot.py: the tfsph Python helpers (tfsphCase) are not on PYTHONPATH: source "
             "etc/tfsphSetup.sh of the tfsph source tree, or <prefix>/share/tfsph/etc/tfsphSetup.sh")

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TOL_L2, TOL_MAX = 0.01, 0.03




def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))

    geometry = open(os.path.join(case, "constant/geometry")).read()
    schemes = open(os.path.join(case, "system/sphSchemes")).read()
    phases = open(os.path.join(case, "constant/phaseProperties")).read()
    dx = number(geometry, "particleSpacing")
    hdx = number(schemes, "hdx")
    h = hdx * dx
    rho0 = number(phases, "rho0")
    g = abs(vector(phases, r"^\s*gravity\s*:")[1])
    block_max = vector(geometry, r"name:\s*pool.*?max:\s*")
    width, H = block_max[0], block_max[1]      # water box [0, width] x [0, H]
    rho_gH = rho0 * g * H

    times = write_times(case, "water")
    t_last = times[-1]
    csv = os.path.join(pp, "water_last.csv")
    subprocess.run([app("tfsphToCsv", case), "-case", case, "--block", "water", "--time", repr(t_last),
                    "--output", csv], check=True, stdout=subprocess.DEVNULL)
    d = np.genfromtxt(csv, delimiter=",", names=True)
    x, y, p = d["x"], d["y"], d["pressure"]
    speed = np.sqrt(d["velocity_0"] ** 2 + d["velocity_1"] ** 2 + d["velocity_2"] ** 2)

    exact = rho0 * g * (H - y)
    e = (p - exact) / rho_gH
    inside = (x > 2 * h) & (x < width - 2 * h) & (y > 2 * h) & (y < H - h)
    n = int(inside.sum())
    if n < 10:
        sys.exit(f"plot.py: only {n} particles in the measuring region")
    l2 = float(np.sqrt(np.mean(e[inside] ** 2)))
    emax = float(np.max(np.abs(e[inside])))
    vmax = float(speed.max())

    with open(os.path.join(pp, "pressureProfile.csv"), "w") as f:
        f.write("x,y,depth,p,p_exact,err_rel_rhogH,in_metric\n")
        for k in np.argsort(-y):
            f.write(f"{x[k]:.6g},{y[k]:.6g},{H-y[k]:.6g},{p[k]:.6g},{exact[k]:.6g},{e[k]:.5g},{int(inside[k])}\n")
    layer = np.floor(y / dx).astype(int)
    rows = []
    for k in sorted(set(layer[inside])):
        sel = inside & (layer == k)
        yc = (k + 0.5) * dx
        rows.append((yc, H - yc, p[sel].mean(), rho0 * g * (H - yc), sel.sum()))
    rows = np.array(rows)
    with open(os.path.join(pp, "pressureLayers.csv"), "w") as f:
        f.write("y,depth,p_mean,p_exact,err_rel_rhogH,particles\n")
        for r in rows:
            f.write(f"{r[0]:.6g},{r[1]:.6g},{r[2]:.6g},{r[3]:.6g},{(r[2]-r[3])/rho_gH:.5g},{int(r[4])}\n")

    ok = l2 <= TOL_L2 and emax <= TOL_MAX
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 4.6), sharey=True, gridspec_kw={"width_ratios": [3, 2]})
    a1.plot(p[~inside] / 1e3, (H - y[~inside]), ".", ms=2, color="0.7", label="excluded (2h from walls, h below surface)")
    a1.plot(p[inside] / 1e3, (H - y[inside]), ".", ms=2, color="C0", label=f"particles in the metric ({n})")
    depth = np.linspace(0, H, 50)
    a1.plot(rho0 * g * depth / 1e3, depth, "k-", lw=1.2, label=r"$\rho g (H - y)$")
    a1.set_xlabel("pressure [kPa]")
    a1.set_ylabel("depth H - y [m]")
    a1.invert_yaxis()
    a1.grid(alpha=0.3)
    a1.legend(loc="lower left", fontsize=8)
    a2.plot(100 * e[inside], H - y[inside], ".", ms=2, color="C0", label="particles")
    a2.plot(100 * (rows[:, 2] - rows[:, 3]) / rho_gH, rows[:, 1], "-", color="C3", label="layer mean")
    a2.axvspan(-100 * TOL_MAX, 100 * TOL_MAX, color="0.93", zorder=0, label="max tolerance 3 %")
    a2.set_xlabel(r"$(p - \rho g (H-y)) / \rho g H$ [%]")
    a2.grid(alpha=0.3)
    a2.legend(loc="lower left", fontsize=8)
    fig.suptitle(f"{name}: t = {t_last:g} s, dx = {dx:g} m, h = {h:g} m; error L2 {100*l2:.2f} % (tol 1 %), "
                 f"max {100*emax:.2f} % (tol 3 %) of $\\rho g H$", fontsize=9)
    fig.tight_layout()
    png = os.path.join(pp, "pressure.png")
    fig.savefig(png, dpi=130)

    print(f"{name}: pressure at t = {t_last:g} s against rho g (H - y), H = {H:g} m, rho g H = {rho_gH:.1f} Pa; "
          f"{n} of {len(p)} particles (2h = {2*h:g} m from the walls, h below the surface)")
    print(f"  L2 error  {100*l2:.3f} % of rho g H (tolerance {100*TOL_L2:.0f} %) {'PASS' if l2 <= TOL_L2 else 'FAIL'}")
    print(f"  max error {100*emax:.3f} % of rho g H (tolerance {100*TOL_MAX:.0f} %) {'PASS' if emax <= TOL_MAX else 'FAIL'}")
    print(f"  max speed {vmax:.3g} m/s = {100*vmax/np.sqrt(g*H):.3f} % of sqrt(g H) (information; reference asks < 1 %)")
    print(f"  wrote {os.path.relpath(png)}, postProcessing/pressureProfile.csv, postProcessing/pressureLayers.csv")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
