#!/usr/bin/env python3
"""Granular column collapse: toe, height at the wall and speed against time, and the final deposit.

Exports the soil at every write time with tfsphToCsv and computes, per write time, the toe (largest x
of the soil + dx/2), the height at the left wall (largest y + dx/2 of the particles with x < dx),
the largest speed and the total mass. The final free surface is the largest y + dx/2 in bins of
width 2 dx. Writes postProcessing/collapse.csv (t, toe, heightAtWall, vmax, mass),
postProcessing/profile.csv (final surface), postProcessing/soil_last.csv (the soil at the last write
time) and postProcessing/collapse.png.

Acceptance (tests/data/granularCollapse_Bui2008.md, Bui et al. 2008): final toe in
[0.30, 0.40] m; height at the wall within 5 % of H0; at rest (max |v| < 1e-3 m/s) by t = 1 s; free
surface monotone (no bin higher than the one to its left by more than dx); mass conserved (relative
change < 1e-12, particle count unchanged). Exit status 1 if any check fails.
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

TOE_BAND = (0.30, 0.40)   # [m] acceptance band of the final toe
TOL_HEIGHT = 0.05         # relative change of the height at the wall
V_REST = 1e-3             # [m/s] "at rest"
T_REST = 1.0              # [s] at rest by this time
TOL_MASS = 1e-12          # relative change of the total mass




def export(case, t, csv):
    subprocess.run([app("tfsphToCsv", case), "-case", case, "--block", "soil", "--time", repr(t),
                    "--output", csv], check=True, stdout=subprocess.DEVNULL)
    return np.genfromtxt(csv, delimiter=",", names=True)


def surface(x, y, dx, width):
    """Largest y + dx/2 in bins [k w, (k+1) w) from x = 0 to the toe; NaN where a bin is empty."""
    nb = int(np.ceil((x.max() + 0.5 * dx) / width))
    k = np.clip(np.floor(x / width).astype(int), 0, nb - 1)
    top = np.full(nb, np.nan)
    for b in range(nb):
        sel = k == b
        if sel.any():
            top[b] = y[sel].max() + 0.5 * dx
    return (np.arange(nb) + 0.5) * width, top


def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))

    geometry = open(os.path.join(case, "constant/geometry")).read()
    dx = number(geometry, "particleSpacing")
    cmin = vector(geometry, r"name:\s*column.*?min:\s*")
    cmax = vector(geometry, r"name:\s*column.*?max:\s*")
    L0, H0 = cmax[0] - cmin[0], cmax[1] - cmin[1]   # column [0, L0] x [0, H0] against the wall x = 0
    bin_w = 2 * dx

    times = write_times(case, "soil")
    if len(times) < 2:
        sys.exit("plot.py: fewer than two write times of the soil")
    tmp = os.path.join(pp, "soil_tmp.csv")
    rows, first, last = [], None, None
    for t in times:
        d = export(case, t, tmp)
        x, y = d["x"], d["y"]
        speed = np.sqrt(d["velocity_0"] ** 2 + d["velocity_1"] ** 2 + d["velocity_2"] ** 2)
        wall = x < dx
        h_wall = y[wall].max() + 0.5 * dx if wall.any() else 0.0
        rows.append((t, x.max() + 0.5 * dx, h_wall, speed.max(), d["mass"].sum(), len(x)))
        if first is None:
            first = d
        last = d
    os.replace(tmp, os.path.join(pp, "soil_last.csv"))
    r = np.array(rows)
    t, toe, hwall, vmax, mass, count = r.T

    with open(os.path.join(pp, "collapse.csv"), "w") as f:
        f.write("t,toe,heightAtWall,vmax,mass\n")
        for row in rows:
            f.write(f"{row[0]:.6g},{row[1]:.6g},{row[2]:.6g},{row[3]:.6g},{row[4]:.10g}\n")
    xb, top = surface(last["x"], last["y"], dx, bin_w)
    with open(os.path.join(pp, "profile.csv"), "w") as f:
        f.write("x,height\n")
        for a, b in zip(xb, top):
            f.write(f"{a:.6g},{b:.6g}\n")

    # checks
    toe_f, h_f, v_f, t_f = toe[-1], hwall[-1], vmax[-1], t[-1]
    ok_toe = TOE_BAND[0] <= toe_f <= TOE_BAND[1]
    dh = (h_f - H0) / H0
    ok_h = abs(dh) <= TOL_HEIGHT
    at_rest = np.nonzero(vmax >= V_REST)[0]          # the deposit is at rest after the last such time
    t_rest = t[at_rest[-1] + 1] if len(at_rest) and at_rest[-1] + 1 < len(t) else (t[0] if not len(at_rest) else np.nan)
    k_rest = int(np.searchsorted(t, T_REST - 1e-9))   # first write time >= T_REST
    v_check = vmax[k_rest] if k_rest < len(t) else v_f
    t_check = t[k_rest] if k_rest < len(t) else t_f
    ok_rest = v_check < V_REST
    valid = ~np.isnan(top)
    rise = np.diff(top[valid])
    max_rise = float(rise.max()) if len(rise) else 0.0
    ok_mono = max_rise <= dx
    dm = float(np.max(np.abs(mass - mass[0])) / mass[0])
    ok_mass = dm < TOL_MASS and np.all(count == count[0])
    ok = ok_toe and ok_h and ok_rest and ok_mono and ok_mass

    # figure
    fig = plt.figure(figsize=(11, 7.2))
    grid = fig.add_gridspec(2, 2, height_ratios=[1, 1])
    a1, a2, a3 = fig.add_subplot(grid[0, :]), fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])
    sc = a1.scatter(last["x"], last["y"], s=2, c=last["plasticStrain"], cmap="viridis", vmin=0,
                    vmax=max(np.percentile(last["plasticStrain"], 95), 1e-12), rasterized=True)
    fig.colorbar(sc, ax=a1, label="equivalent plastic strain", pad=0.01, shrink=0.8)
    a1.plot([0, 0, L0, L0], [0, H0, H0, 0], "k--", lw=1, label=f"initial column {L0:g} x {H0:g} m")
    a1.step(np.r_[xb - bin_w / 2, xb[-1] + bin_w / 2], np.r_[top, top[-1]], where="post", color="C3", lw=1.2,
            label=f"surface at t = {t_f:g} s (bins of 2 dx)")
    a1.axvspan(*TOE_BAND, color="C2", alpha=0.15, label="acceptance: toe in [0.30, 0.40] m")
    a1.axvline(toe_f, color="C3", ls=":", lw=1)
    a1.set_xlim(-0.01, max(TOE_BAND[1], toe_f) + 0.03)
    a1.set_ylim(0, 1.6 * H0)
    a1.set_aspect("equal")
    a1.set_xlabel("x [m]")
    a1.set_ylabel("y [m]")
    a1.legend(fontsize=7, loc="upper right")
    a2.axhspan(*TOE_BAND, color="C2", alpha=0.15, label="acceptance band")
    a2.plot(t, toe, "-o", ms=2.5, color="C3", label="toe (max x + dx/2)")
    a2.plot(t, hwall, "-", color="C0", label="height at the wall")
    a2.axhline(H0, color="C0", ls=":", lw=0.8)
    a2.set_xlabel("t [s]")
    a2.set_ylabel("[m]")
    a2.grid(alpha=0.3)
    a2.legend(fontsize=7, loc="center right")
    a3.semilogy(t, np.maximum(vmax, 1e-8), "-", color="k", label="max |v|")
    a3.axhline(V_REST, color="C2", ls="--", lw=1, label=f"{V_REST:g} m/s")
    a3.set_xlabel("t [s]")
    a3.set_ylabel("max |v| [m/s]")
    a3.grid(alpha=0.3, which="both")
    a3.legend(fontsize=7)
    fig.suptitle(f"{name}: dx = {dx:g} m, {len(last['x'])} particles; final toe {toe_f:.3f} m "
                 f"({'in' if ok_toe else 'OUTSIDE'} [0.30, 0.40] m), height at the wall {h_f:.4f} m "
                 f"(H0 = {H0:g} m)", fontsize=9)
    fig.tight_layout()
    png = os.path.join(pp, "collapse.png")
    fig.savefig(png, dpi=130)

    def verdict(b):
        return "PASS" if b else "FAIL"

    print(f"{name}: granular collapse, L0 = {L0:g} m, H0 = {H0:g} m, dx = {dx:g} m, "
          f"{int(count[0])} particles, {len(t)} write times to t = {t_f:g} s")
    print(f"  {verdict(ok_toe)}: final toe {toe_f:.4f} m {'inside' if ok_toe else 'outside'} "
          f"[{TOE_BAND[0]:.2f}, {TOE_BAND[1]:.2f}] m; (L - L0)/L0 = {(toe_f - L0) / L0:.3f}, "
          f"over a = H0/L0 = {H0 / L0:g}: lambda = {(toe_f - L0) / L0 / (H0 / L0):.2f} (reference 1.2-1.8)")
    print(f"  {verdict(ok_h)}: height at the wall {h_f:.4f} m, {100 * dh:+.2f} % of H0 (tolerance 5 %)")
    rest_txt = f"below the limit from t = {t_rest:g} s on" if not np.isnan(t_rest) else "not yet below the limit"
    print(f"  {verdict(ok_rest)}: max |v| {v_check:.3g} m/s at t = {t_check:g} s (limit {V_REST:g} m/s "
          f"by t = {T_REST:g} s{'; the run ends earlier' if t_f < T_REST - 1e-9 else ''}); {rest_txt}")
    print(f"  {verdict(ok_mono)}: free surface monotone: largest rise between bins of 2 dx "
          f"{max_rise / dx:.2f} dx (limit 1 dx)")
    print(f"  {verdict(ok_mass)}: mass {mass[0]:.6g} kg, largest relative change {dm:.2g} (limit {TOL_MASS:g}), "
          f"particles {int(count.min())}-{int(count.max())}")
    print(f"  wrote {os.path.relpath(png)}, postProcessing/collapse.csv, postProcessing/profile.csv, "
          f"postProcessing/soil_last.csv")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
