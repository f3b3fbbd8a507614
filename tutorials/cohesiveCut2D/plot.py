#!/usr/bin/env python3
"""Cohesive vertical cuts: a short cut (this case) stands, a tall one (tallCut/) fails.

For each case, exports the soil at every write time with tfsphToCsv and computes the toe displacement
(largest x of the soil + dx/2, minus the block's width W), the crest settlement (mean downward
displacement of the particles that start in the top layer within 2 dx of the free face, followed by
id) and the largest speed. The final free surface is the largest y + dx/2 in bins of width 2 dx.
Writes postProcessing/cut.csv (case, H, t, toeDisplacement, crestSettlement, vmax),
postProcessing/profiles.csv (case, x, height at the last write time) and postProcessing/cut.png.

Reference: the critical height of a vertical cut in purely cohesive soil, H_c = 3.83 c / (rho g)
(Taylor's stability number for phi = 0; upper bound 4 c / (rho g)).
Checks: the short cut stands (toe moves < dx/2, crest settles < dx, max |v| < 1e-2 m/s at the last
write time); the tall cut fails (toe moves > 10 dx). Exit status 1 if any check fails.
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

TALL = "tallCut"
STABILITY_NUMBER = 3.83   # Taylor, vertical cut, phi = 0
V_STANDS = 1e-2           # [m/s]




def read_case(case, tool):
    """Per write time: toe displacement, crest settlement, max |v|; and the final surface."""
    geometry = open(os.path.join(case, "constant/geometry")).read()
    phases = open(os.path.join(case, "constant/phaseProperties")).read()
    dx = number(geometry, "particleSpacing")
    bmin = vector(geometry, r"name:\s*cut.*?min:\s*")
    bmax = vector(geometry, r"name:\s*cut.*?max:\s*")
    W, H = bmax[0] - bmin[0], bmax[1] - bmin[1]
    rho = number(phases, "rho0")
    c = number(phases, "cohesion")
    g = abs(vector(phases, r"^\s*gravity\s*:")[1])
    times = write_times(case, "soil")
    if len(times) < 2:
        sys.exit(f"plot.py: fewer than two write times of the soil in {case}")
    tmp = os.path.join(case, "postProcessing", "soil_tmp.csv")
    os.makedirs(os.path.dirname(tmp), exist_ok=True)
    rows, crest_ids, y0, last = [], None, None, None
    for t in times:
        subprocess.run([tool, "-case", case, "--block", "soil", "--time", repr(t), "--output", tmp],
                       check=True, stdout=subprocess.DEVNULL)
        d = np.genfromtxt(tmp, delimiter=",", names=True)
        order = np.argsort(d["id"])
        d = d[order]
        if crest_ids is None:
            crest = (d["y"] > H - dx) & (d["x"] > W - 2 * dx)
            crest_ids, y0 = d["id"][crest], d["y"][crest]
        sel = np.isin(d["id"], crest_ids)
        speed = np.sqrt(d["velocity_0"] ** 2 + d["velocity_1"] ** 2 + d["velocity_2"] ** 2)
        rows.append((t, d["x"].max() + 0.5 * dx - W, float(np.mean(y0 - d["y"][sel])), speed.max()))
        last = d
    os.remove(tmp)
    nb = int(np.ceil((last["x"].max() + 0.5 * dx) / (2 * dx)))
    k = np.clip(np.floor(last["x"] / (2 * dx)).astype(int), 0, nb - 1)
    top = np.array([last["y"][k == b].max() + 0.5 * dx if (k == b).any() else np.nan for b in range(nb)])
    return {"dx": dx, "W": W, "H": H, "Hc": STABILITY_NUMBER * c / (rho * g), "c": c,
            "rows": np.array(rows), "xb": (np.arange(nb) + 0.5) * 2 * dx, "top": top, "last": last,
            "n": len(last)}


def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))
    tool = app("tfsphToCsv", case)
    tall_dir = os.path.join(case, TALL)
    if not os.path.isdir(tall_dir):
        sys.exit(f"plot.py: no {TALL}/ case in {case}: run ./Allrun")
    cases = {"short": read_case(case, tool), "tall": read_case(tall_dir, tool)}

    with open(os.path.join(pp, "cut.csv"), "w") as f:
        f.write("case,H,t,toeDisplacement,crestSettlement,vmax\n")
        for key, r in cases.items():
            for t, toe, crest, v in r["rows"]:
                f.write(f"{key},{r['H']:.6g},{t:.6g},{toe:.6g},{crest:.6g},{v:.6g}\n")
    with open(os.path.join(pp, "profiles.csv"), "w") as f:
        f.write("case,x,height\n")
        for key, r in cases.items():
            for a, b in zip(r["xb"], r["top"]):
                f.write(f"{key},{a:.6g},{b:.6g}\n")

    s, tl = cases["short"], cases["tall"]
    dx = s["dx"]
    s_toe, s_crest, s_v = s["rows"][-1, 1], s["rows"][-1, 2], s["rows"][-1, 3]
    t_toe = tl["rows"][-1, 1]
    checks = [
        (s_toe < 0.5 * dx, f"short cut (H = {s['H']:g} m = {s['H'] / s['Hc']:.2f} H_c) stands: toe moved "
                           f"{s_toe * 1e3:.2f} mm = {s_toe / dx:.3f} dx (limit 0.5 dx)"),
        (s_crest < dx, f"short cut: crest settled {s_crest * 1e3:.2f} mm = {s_crest / dx:.3f} dx (limit 1 dx)"),
        (s_v < V_STANDS, f"short cut: max |v| {s_v:.3g} m/s at t = {s['rows'][-1, 0]:g} s (limit {V_STANDS:g} m/s)"),
        (t_toe > 10 * tl["dx"], f"tall cut (H = {tl['H']:g} m = {tl['H'] / tl['Hc']:.2f} H_c) fails: toe moved "
                                f"{t_toe:.3f} m = {t_toe / tl['dx']:.1f} dx (limit > 10 dx); crest settled "
                                f"{tl['rows'][-1, 2]:.3f} m, max |v| {tl['rows'][-1, 3]:.3g} m/s at "
                                f"t = {tl['rows'][-1, 0]:g} s"),
    ]
    ok = all(c for c, _ in checks)

    fig = plt.figure(figsize=(12, 5.2))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.5, 1])
    a1, a2, a3 = fig.add_subplot(grid[:, 0]), fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])
    colors = {"short": "C0", "tall": "C3"}
    for key in ("tall", "short"):   # the short cut's particles on top
        r = cases[key]
        a1.plot(r["last"]["x"], r["last"]["y"], ".", ms=2, color=colors[key], alpha=0.3 if key == "tall" else 0.6,
                rasterized=True)
    for key, r in cases.items():
        color = colors[key]
        lab = f"H = {r['H']:g} m = {r['H'] / r['Hc']:.2f} H_c"
        a1.plot([0, r["W"], r["W"]], [r["H"], r["H"], 0], "--", color=color, lw=1, label=f"{lab}, initial")
        a1.step(np.r_[r["xb"] - dx, r["xb"][-1] + dx], np.r_[r["top"], r["top"][-1]], where="post", color=color,
                lw=1.2, label=f"{lab}, t = {r['rows'][-1, 0]:g} s")
        t = r["rows"][:, 0]
        a2.plot(t, r["rows"][:, 1] / r["dx"], "-", color=color, label=f"toe, {lab}")
        a2.plot(t, r["rows"][:, 2] / r["dx"], "--", color=color, label=f"crest settlement, {lab}")
        a3.semilogy(t, np.maximum(r["rows"][:, 3], 1e-8), "-", color=color, label=lab)
    a1.set_aspect("equal")
    a1.set_xlabel("x [m]")
    a1.set_ylabel("y [m]")
    a1.legend(fontsize=7, loc="upper right")
    a2.axhline(10, color="C3", ls=":", lw=0.8)
    a2.axhline(0.5, color="C0", ls=":", lw=0.8)
    a2.set_yscale("symlog", linthresh=1)
    a2.set_ylabel("displacement / dx")
    a2.grid(alpha=0.3)
    a2.legend(fontsize=6)
    a3.axhline(V_STANDS, color="k", ls=":", lw=0.8)
    a3.set_xlabel("t [s]")
    a3.set_ylabel("max |v| [m/s]")
    a3.grid(alpha=0.3, which="both")
    a3.legend(fontsize=7)
    fig.suptitle(f"{name}: c = {s['c']:g} Pa, phi = 0, H_c = 3.83 c/(rho g) = {s['Hc']:.3f} m, dx = {dx:g} m; "
                 f"short cut {'stands' if all(c for c, _ in checks[:3]) else 'does NOT stand'}, "
                 f"tall cut {'fails' if checks[3][0] else 'does NOT fail'}", fontsize=9)
    fig.tight_layout()
    png = os.path.join(pp, "cut.png")
    fig.savefig(png, dpi=130)

    print(f"{name}: vertical cuts in cohesive soil, c = {s['c']:g} Pa, H_c = {s['Hc']:.4f} m, dx = {dx:g} m "
          f"({s['n']} and {tl['n']} particles)")
    for c, text in checks:
        print(f"  {'PASS' if c else 'FAIL'}: {text}")
    print(f"  wrote {os.path.relpath(png)}, postProcessing/cut.csv, postProcessing/profiles.csv")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
