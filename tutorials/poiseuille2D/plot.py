#!/usr/bin/env python3
"""Poiseuille start-up flow: v_x(y) at six times against the series solution of Morris, Fox & Zhu (1997).

For each target time t = 0.0225, 0.045, 0.1125, 0.225, 0.5, 1.0 s exports the water at the nearest
write time with tfsphToCsv (postProcessing/water_<t>.csv), averages v_x over the particle layers
(y bins of width dx) and compares with

    v_x(y,t) = F/(2 nu) y (L - y)
               - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin(pi y (2n+1)/L) exp(-(2n+1)^2 pi^2 nu t / L^2)

(200 terms, evaluated at the write time itself). Writes postProcessing/velocityProfiles.csv,
postProcessing/velocityErrors.csv and postProcessing/velocityProfiles.png.

Metric (tests/data/poiseuille_Morris1997.md, same as tests/validation/PoiseuilleTest.cpp):
L2 over the layers of (v_layer - v_exact), relative to v0 = F L^2 / (8 nu). Tolerance: <= 2 % at every
time, <= 1 % at steady state (t = 1 s). Exit status 1 if any fails.
"""
import os
import subprocess
import sys

import numpy as np

try:  # tutorials/common, on PYTHONPATH once etc/tfsphSetup.sh is sourced (TFSPH_PYTHON)
    from tfsphCase import app, case_from_args, write_times
except ModuleNotFoundError:
    sys.exit("plot.py: the tfsph Python helpers (tfsphCase) are not on PYTHONPATH: source "
             "etc/tfsphSetup.sh of the tfsph source tree, or <prefix>/share/tfsph/etc/tfsphSetup.sh")

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

L, NU, F = 1e-3, 1e-6, 2e-4
V0 = F * L * L / (8 * NU)          # 2.5e-5 m/s
TIMES = [0.0225, 0.045, 0.1125, 0.225, 0.5, 1.0]
TOL, TOL_STEADY = 0.02, 0.01


def series(y, t, terms=200):
    v = F / (2 * NU) * y * (L - y)
    for n in range(terms):
        k = 2 * n + 1
        v = v - 4 * F * L * L / (NU * np.pi ** 3 * k ** 3) * np.sin(np.pi * y * k / L) * np.exp(
            -k * k * np.pi ** 2 * NU * t / (L * L))
    return v


def particle_spacing(case):
    for line in open(os.path.join(case, "constant/geometry")):
        if line.strip().startswith("particleSpacing:"):
            return float(line.split(":")[1].split("#")[0])
    sys.exit("plot.py: no particleSpacing in constant/geometry")


def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))
    assert abs(series(L / 2, 0.0225) - 4.4655e-6) < 1e-9 and abs(series(L / 4, 0.225) - 1.6770e-5) < 1e-9

    dx = particle_spacing(case)
    available = write_times(case, "water")
    exe = app("tfsphToCsv", case)
    results = []
    for target in TIMES:
        t = min(available, key=lambda w: abs(w - target))
        csv = os.path.join(pp, f"water_{target:g}.csv")
        subprocess.run([exe, "-case", case, "--block", "water", "--time", repr(t), "--output", csv],
                       check=True, stdout=subprocess.DEVNULL)
        d = np.genfromtxt(csv, delimiter=",", names=True)
        y, vx = d["y"], d["velocity_0"]
        layer = np.round(y / dx - 0.5).astype(int)     # same binning as PoiseuilleTest.cpp
        ks = np.unique(layer)
        yl = (ks + 0.5) * dx
        vl = np.array([vx[layer == k].mean() for k in ks])
        ex = series(yl, t)
        err = float(np.sqrt(np.mean((vl - ex) ** 2)) / V0)
        tol = TOL_STEADY if target == TIMES[-1] else TOL
        results.append(dict(target=target, t=t, y=yl, v=vl, exact=ex, err=err, tol=tol, yp=y, vp=vx))

    with open(os.path.join(pp, "velocityProfiles.csv"), "w") as f:
        f.write("t_target,t,y,v_x_layer,v_x_series,v_over_v0,series_over_v0\n")
        for r in results:
            for yy, vv, ee in zip(r["y"], r["v"], r["exact"]):
                f.write(f"{r['target']:g},{r['t']:.6g},{yy:.6g},{vv:.6g},{ee:.6g},{vv/V0:.6g},{ee/V0:.6g}\n")
    with open(os.path.join(pp, "velocityErrors.csv"), "w") as f:
        f.write("t_target,t,L2_err_over_v0,tolerance,pass\n")
        for r in results:
            f.write(f"{r['target']:g},{r['t']:.6g},{r['err']:.6g},{r['tol']:g},{int(r['err'] <= r['tol'])}\n")

    ok = all(r["err"] <= r["tol"] for r in results)
    fig, ax = plt.subplots(figsize=(6.8, 5.0))
    yy = np.linspace(0, L, 201)
    for i, r in enumerate(results):
        c = f"C{i}"
        ax.plot(series(yy, r["t"]) / V0, yy / L, "-", color=c, lw=1)
        ax.plot(r["vp"] / V0, r["yp"] / L, ".", color=c, ms=1.5, alpha=0.4)
        ax.plot(r["v"] / V0, r["y"] / L, "o", color=c, ms=4, mfc="none",
                label=f"t = {r['t']:.4g} s: L2 {100*r['err']:.2f} % (tol {100*r['tol']:.0f} %)")
    ax.plot([], [], "k-", lw=1, label="series solution (Morris et al. 1997)")
    ax.plot([], [], "ko", mfc="none", ms=4, label="tfsph layer mean (dots: particles)")
    ax.set_xlabel(r"$v_x / v_0$,  $v_0 = F L^2 / 8\nu$ = 2.5e-5 m/s")
    ax.set_ylabel("y / L")
    ax.set_xlim(0, 1.05)
    ax.set_ylim(0, 1)
    ax.grid(alpha=0.3)
    ax.legend(loc="center left", fontsize=7.5, bbox_to_anchor=(1.01, 0.5))
    ax.set_title(f"{name}: {int(round(L/dx))} particles across L, L2 error as % of $v_0$", fontsize=9)
    fig.tight_layout()
    png = os.path.join(pp, "velocityProfiles.png")
    fig.savefig(png, dpi=130, bbox_inches="tight")

    print(f"{name}: v_x(y) against the Morris et al. (1997) series, {int(round(L/dx))} particles across L, "
          f"L2 error of the layer means as % of v0 = {V0:g} m/s")
    for r in results:
        print(f"  t = {r['t']:.4g} s (target {r['target']:g}): L2 {100*r['err']:.3f} % (tolerance "
              f"{100*r['tol']:.0f} %) {'PASS' if r['err'] <= r['tol'] else 'FAIL'}")
    print(f"  wrote {os.path.relpath(png)}, postProcessing/velocityProfiles.csv, postProcessing/velocityErrors.csv")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
