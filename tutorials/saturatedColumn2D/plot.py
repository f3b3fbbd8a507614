#!/usr/bin/env python3
"""Saturated soil at rest under water: pore pressure and effective stress against depth.

Exports the water and the soil at the last write time with tfsphToCsv, compares
  the pore pressure p at the water particles with rho_w g (H_w - y), and
  the soil's effective vertical stress -sigma_yy with its buoyant weight
  phi_s0 (rho~_s - rho_w) g (H_s - y), rho~_s = rho0 / phi0 of the soil,
and writes postProcessing/profiles.csv (layer means), postProcessing/saturatedColumn.png.

Metric (issue 10, validation 1), over the particles farther than 2h from the side walls: the
largest error of p in % of rho_w g H_w; the largest error of the layer means of sigma'_yy (layers
of dx: the reference is a profile in y) in % of the buoyant weight at the floor, with the
largest particle error as information (the corners of floor and side walls, where the walls'
extrapolated stress meets two walls, reach 2.4 % a few dx beyond 2h); the largest speed in % of
sqrt(g H_w). Tolerance: 2 %, 2 %, 1 %. Exit status 1 if one fails.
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

TOL_P, TOL_S, TOL_V = 0.02, 0.02, 0.01


def export(case, pp, block, t):
    csv = os.path.join(pp, f"{block}_last.csv")
    subprocess.run([app("tfsphToCsv", case), "-case", case, "--block", block, "--time", repr(t),
                    "--output", csv], check=True, stdout=subprocess.DEVNULL)
    return np.genfromtxt(csv, delimiter=",", names=True)


def speed(d):
    return np.sqrt(d["velocity_0"] ** 2 + d["velocity_1"] ** 2 + d["velocity_2"] ** 2)


def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))
    geometry = open(os.path.join(case, "constant/geometry")).read()
    schemes = open(os.path.join(case, "system/sphSchemes")).read()
    phases = open(os.path.join(case, "constant/phaseProperties")).read()
    dx = number(geometry, "particleSpacing")
    h = number(schemes, "hdx") * dx
    g = abs(vector(phases, r"^\s*gravity\s*:")[1])
    rho_w = number(phases, "rho0")                                  # the first phase: water
    rho_s = float(phases.split("soil:")[1].split("rho0:")[1].split()[0])
    phi = number(phases, "phi0")
    water_max = vector(geometry, r"name:\s*water.*?max:\s*")
    bed_max = vector(geometry, r"name:\s*bed.*?max:\s*")
    width, H_w, H_s = water_max[0], water_max[1], bed_max[1]
    buoyant = rho_s - phi * rho_w                                   # phi_s (rho~_s - rho_w)

    t = write_times(case, "water")[-1]
    w, s = export(case, pp, "water", t), export(case, pp, "soil", t)
    inside_w = (w["x"] > 2 * h) & (w["x"] < width - 2 * h)
    inside_s = (s["x"] > 2 * h) & (s["x"] < width - 2 * h)
    p_ref = rho_w * g * (H_w - w["y"])
    s_ref = buoyant * g * (H_s - s["y"])
    sigma_v = -s["stress_4"]                                        # -sigma_yy, compression positive
    e_p = np.abs(w["pressure"] - p_ref)[inside_w].max() / (rho_w * g * H_w)
    e_s_particle = np.abs(sigma_v - s_ref)[inside_s].max() / (buoyant * g * H_s)
    vmax = max(speed(w).max(), speed(s).max()) / np.sqrt(g * H_w)

    rows = []
    for k in range(int(round(H_w / dx))):
        yc = (k + 0.5) * dx
        sw = inside_w & (np.abs(w["y"] - yc) < dx / 2)
        ss = inside_s & (np.abs(s["y"] - yc) < dx / 2)
        rows.append((yc, w["pressure"][sw].mean() if sw.any() else np.nan, rho_w * g * (H_w - yc),
                     sigma_v[ss].mean() if ss.any() else np.nan,
                     buoyant * g * (H_s - yc) if yc < H_s else np.nan,
                     w["liquidFraction"][sw].mean() if sw.any() else np.nan))
    rows = np.array(rows)
    soil_rows = rows[rows[:, 0] < H_s]
    e_s = np.nanmax(np.abs(soil_rows[:, 3] - soil_rows[:, 4])) / (buoyant * g * H_s)
    with open(os.path.join(pp, "profiles.csv"), "w") as f:
        f.write("y,p_mean,p_exact,sigma_v_mean,sigma_v_exact,phi_l_mean\n")
        for r in rows:
            f.write(",".join(f"{v:.6g}" for v in r) + "\n")

    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(11, 4.6), sharey=True)
    a1.plot(w["pressure"][inside_w] / 1e3, w["y"][inside_w], ".", ms=2, label="water particles")
    a1.plot(rows[:, 2] / 1e3, rows[:, 0], "k-", lw=1, label=r"$\rho_w g (H_w - y)$")
    a1.axhline(H_s, color="0.6", ls="--", lw=0.8)
    a1.set_xlabel("pore pressure [kPa]")
    a1.set_ylabel("y [m]")
    a2.plot(sigma_v[inside_s] / 1e3, s["y"][inside_s], ".", ms=2, color="C1", label="soil particles")
    a2.plot(rows[:, 4] / 1e3, rows[:, 0], "k-", lw=1, label=r"$\phi_s(\tilde\rho_s - \rho_w) g (H_s - y)$")
    a2.set_xlabel(r"effective vertical stress $-\sigma'_{yy}$ [kPa]")
    a3.plot(rows[:, 5], rows[:, 0], "-", color="C2", label=r"$\phi_l$ (Eq. 23/24)")
    a3.set_xlabel(r"water volume fraction $\phi_l$")
    for a in (a1, a2, a3):
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper right")
    ok = e_p <= TOL_P and e_s <= TOL_S and vmax <= TOL_V
    fig.suptitle(f"{name}: t = {t:g} s, dx = {dx:g} m; max error p {100*e_p:.2f} % (tol 2 %), "
                 f"sigma' layers {100*e_s:.2f} % (tol 2 %), max speed {100*vmax:.3f} % of sqrt(g H_w) (tol 1 %)",
                 fontsize=9)
    fig.tight_layout()
    png = os.path.join(pp, "saturatedColumn.png")
    fig.savefig(png, dpi=130)
    print(f"{name}: t = {t:g} s, H_w = {H_w:g} m, H_s = {H_s:g} m, {inside_w.sum()} water and "
          f"{inside_s.sum()} soil particles farther than 2h = {2*h:g} m from the side walls")
    print(f"  pore pressure max error {100*e_p:.3f} % of rho_w g H_w (tolerance 2 %) {'PASS' if e_p <= TOL_P else 'FAIL'}")
    print(f"  effective stress: largest error of the layer means {100*e_s:.3f} % of the buoyant weight at the "
          f"floor (tolerance 2 %) {'PASS' if e_s <= TOL_S else 'FAIL'}; largest particle error "
          f"{100*e_s_particle:.3f} % (information)")
    print(f"  max speed {100*vmax:.4f} % of sqrt(g H_w) (tolerance 1 %) {'PASS' if vmax <= TOL_V else 'FAIL'}")
    print(f"  wrote {os.path.relpath(png)}, postProcessing/profiles.csv")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
