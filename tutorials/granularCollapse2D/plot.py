#!/usr/bin/env python3
"""Granular column collapse: the deposit against the experiment of Bui et al. (2008).

Exports the soil at every write time with tfsphToCsv and computes, per write time, the farthest
particle (largest x + dx/2), the height at the left wall (largest y + dx/2 of the particles with
x < dx), the largest speed and the total mass; at the last write time the deposit's thickness in
columns 2 dx wide, where it falls to 10 mm and 5 mm (the toes), and its RMS distance from the
experiment's surface (granularCollapse_Bui2008_surface.csv, 23 points), all as
tutorials/common/granularDeposit.py defines them. Writes postProcessing/collapse.csv (t, farthest,
heightAtWall, vmax, mass), postProcessing/profile.csv (final thickness per column),
postProcessing/soil_last.csv (the soil at the last write time) and postProcessing/collapse.png.

Acceptance (tests/data/granularCollapse_Bui2008.md, final state at t = 1 s): the 10 mm toe in
[0.350, 0.386] m (5 % of 0.368 m) and the 5 mm toe in [0.356, 0.436] m (10 % of 0.396 m), judged at
dx <= 2.5 mm only (a thinner deposit than 2 dx is not resolved); RMS of the surface at most 5 mm;
height at the wall within 5 % of H0; at rest (max |v| < 1e-3 m/s); mass conserved (relative
change < 1e-12, particle count unchanged). Exit status 1 if any check fails.
"""
import os
import subprocess
import sys

import numpy as np

try:  # tutorials/common, on PYTHONPATH once etc/tfsphSetup.sh is sourced (TFSPH_PYTHON)
    from tfsphCase import app, case_from_args, number, vector, write_times
    import granularDeposit as deposit
except ModuleNotFoundError:
    sys.exit("plot.py: the tfsph Python helpers (tfsphCase, granularDeposit) are not on PYTHONPATH: "
             "source etc/tfsphSetup.sh of the tfsph source tree, or "
             "<prefix>/share/tfsph/etc/tfsphSetup.sh")

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TOE10 = (0.350, 0.386)    # [m] where the deposit is 10 mm thick: 0.368 m +- 5 %
TOE5 = (0.356, 0.436)     # [m] where it is 5 mm thick: 0.396 m +- 10 %
DX_RESOLVED = 0.0025      # [m] the toes are judged at dx <= 2.5 mm
TOL_RMS = 0.005           # [m] RMS of the surface against the experiment
TOL_HEIGHT = 0.05         # relative change of the height at the wall
V_REST = 1e-3             # [m/s] "at rest"
TOL_MASS = 1e-12          # relative change of the total mass
EXPERIMENT = "granularCollapse_Bui2008_surface.csv"


def export(case, t, csv):
    subprocess.run([app("tfsphToCsv", case), "-case", case, "--block", "soil", "--time", repr(t),
                    "--output", csv], check=True, stdout=subprocess.DEVNULL)
    return np.genfromtxt(csv, delimiter=",", names=True)


def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))

    geometry = open(os.path.join(case, "constant/geometry")).read()
    dx = number(geometry, "particleSpacing")
    cmin = vector(geometry, r"name:\s*column.*?min:\s*")
    cmax = vector(geometry, r"name:\s*column.*?max:\s*")
    tmax = vector(geometry, r"name:\s*tank.*?max:\s*")
    L0, H0 = cmax[0] - cmin[0], cmax[1] - cmin[1]   # column [0, L0] x [0, H0] against the wall x = 0
    x_exp, h_exp = deposit.read_surface(os.path.join(case, EXPERIMENT))

    times = write_times(case, "soil")
    if len(times) < 2:
        sys.exit("plot.py: fewer than two write times of the soil")
    tmp = os.path.join(pp, "soil_tmp.csv")
    rows, last = [], None
    for t in times:
        d = export(case, t, tmp)
        x, y = d["x"], d["y"]
        speed = np.sqrt(d["velocity_0"] ** 2 + d["velocity_1"] ** 2 + d["velocity_2"] ** 2)
        wall = x < dx
        h_wall = y[wall].max() + 0.5 * dx if wall.any() else 0.0
        rows.append((t, x.max() + 0.5 * dx, h_wall, speed.max(), d["mass"].sum(), len(x)))
        last = d
    os.replace(tmp, os.path.join(pp, "soil_last.csv"))
    r = np.array(rows)
    t, far, hwall, vmax, mass, count = r.T

    with open(os.path.join(pp, "collapse.csv"), "w") as f:
        f.write("t,farthest,heightAtWall,vmax,mass\n")
        for row in rows:
            f.write(f"{row[0]:.6g},{row[1]:.6g},{row[2]:.6g},{row[3]:.6g},{row[4]:.10g}\n")
    xc, top = deposit.thickness(last["x"], last["y"], dx)
    with open(os.path.join(pp, "profile.csv"), "w") as f:
        f.write("x,thickness\n")
        for a, b in zip(xc, top):
            f.write(f"{a:.6g},{b:.6g}\n")

    # checks
    toe10, toe5 = deposit.toe(xc, top, 0.010), deposit.toe(xc, top, 0.005)
    surface_rms = deposit.rms(xc, top, x_exp, h_exp)
    judged = dx <= DX_RESOLVED + 1e-12
    ok_toe10 = not judged or TOE10[0] <= toe10 <= TOE10[1]
    ok_toe5 = not judged or TOE5[0] <= toe5 <= TOE5[1]
    ok_rms = surface_rms <= TOL_RMS
    h_f, v_f, t_f = hwall[-1], vmax[-1], t[-1]
    dh = (h_f - H0) / H0
    ok_h = abs(dh) <= TOL_HEIGHT
    ok_rest = v_f < V_REST
    ok_tank = far[-1] < tmax[0] - dx
    dm = float(np.max(np.abs(mass - mass[0])) / mass[0])
    ok_mass = dm < TOL_MASS and np.all(count == count[0])
    ok = ok_toe10 and ok_toe5 and ok_rms and ok_h and ok_rest and ok_tank and ok_mass

    # figure
    fig = plt.figure(figsize=(11, 7.2))
    grid = fig.add_gridspec(2, 2, height_ratios=[1, 1])
    a1, a2, a3 = fig.add_subplot(grid[0, :]), fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])
    sc = a1.scatter(last["x"], last["y"], s=2, c=last["plasticStrain"], cmap="viridis", vmin=0,
                    vmax=max(np.percentile(last["plasticStrain"], 95), 1e-12), rasterized=True)
    fig.colorbar(sc, ax=a1, label="equivalent plastic strain", pad=0.01, shrink=0.8)
    a1.plot([0, 0, L0, L0], [0, H0, H0, 0], "k--", lw=1, label=f"initial column {L0:g} x {H0:g} m")
    a1.step(np.r_[xc - dx, xc[-1] + dx], np.r_[top, top[-1]], where="post", color="C3", lw=1.2,
            label=f"simulated surface at t = {t_f:g} s (columns of 2 dx)")
    a1.plot(x_exp, h_exp, "o", ms=4, mfc="none", color="k", label="experiment (Bui et al. 2008)")
    a1.axvspan(*TOE10, ymax=0.25, color="C2", alpha=0.2, label="acceptance: 10 mm toe")
    a1.axvspan(*TOE5, ymax=0.12, color="C1", alpha=0.2, label="acceptance: 5 mm toe")
    a1.set_xlim(-0.01, max(TOE5[1], far[-1]) + 0.03)
    a1.set_ylim(0, 1.6 * H0)
    a1.set_aspect("equal")
    a1.set_xlabel("x [m]")
    a1.set_ylabel("y [m]")
    a1.legend(fontsize=7, loc="upper right")
    a2.plot(t, far, "-o", ms=2.5, color="C3", label="farthest particle (max x + dx/2)")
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
    fig.suptitle(f"{name}: dx = {dx:g} m, {len(last['x'])} particles; toes {toe10:.3f} m (10 mm) and "
                 f"{toe5:.3f} m (5 mm), surface RMS {1e3 * surface_rms:.1f} mm, farthest {far[-1]:.3f} m",
                 fontsize=9)
    fig.tight_layout()
    png = os.path.join(pp, "collapse.png")
    fig.savefig(png, dpi=130)

    def verdict(b):
        return "PASS" if b else "FAIL"

    print(f"{name}: granular collapse, L0 = {L0:g} m, H0 = {H0:g} m, dx = {dx:g} m, "
          f"{int(count[0])} particles, {len(t)} write times to t = {t_f:g} s")
    note = "" if judged else f" (not judged: dx > {1e3 * DX_RESOLVED:g} mm does not resolve it)"
    print(f"  {verdict(ok_toe10)}: 10 mm toe {toe10:.4f} m, {100 * (toe10 / 0.368 - 1):+.1f} % of 0.368 m "
          f"(band [{TOE10[0]:.3f}, {TOE10[1]:.3f}] m){note}")
    print(f"  {verdict(ok_toe5)}: 5 mm toe {toe5:.4f} m, {100 * (toe5 / 0.396 - 1):+.1f} % of 0.396 m "
          f"(band [{TOE5[0]:.3f}, {TOE5[1]:.3f}] m){note}")
    print(f"  {verdict(ok_rms)}: surface RMS {1e3 * surface_rms:.2f} mm against the experiment's 23 points "
          f"(limit {1e3 * TOL_RMS:g} mm)")
    print(f"  {verdict(ok_h)}: height at the wall {h_f:.4f} m, {100 * dh:+.2f} % of H0 (tolerance 5 %)")
    print(f"  {verdict(ok_rest)}: max |v| {v_f:.3g} m/s at t = {t_f:g} s (limit {V_REST:g} m/s)")
    print(f"  {verdict(ok_tank)}: farthest particle {far[-1]:.4f} m, short of the tank's end wall at "
          f"{tmax[0]:g} m (a thin tail of single particles runs beyond the toes)")
    print(f"  {verdict(ok_mass)}: mass {mass[0]:.6g} kg, largest relative change {dm:.2g} (limit {TOL_MASS:g}), "
          f"particles {int(count.min())}-{int(count.max())}")
    print(f"  wrote {os.path.relpath(png)}, postProcessing/collapse.csv, postProcessing/profile.csv, "
          f"postProcessing/soil_last.csv")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
