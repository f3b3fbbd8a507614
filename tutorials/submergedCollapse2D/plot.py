#!/usr/bin/env python3
"""Submerged granular collapse, loose against dense: runout and basal excess pore pressure.

Reads the VTK series of this case (loose, phi_s0 = 0.55) and of dense/ (phi_s0 = 0.60) with
tfsphToCsv and writes, per write time, the runout gain (the farthest soil particle beyond its
start), the largest soil speed and the mean excess pore pressure p - rho_w g (H_w - y) of the
water particles under the column (x < column width, y < 0.02 m): postProcessing/collapse.csv
and postProcessing/collapse.png.

Reference (issue 10, validation 4): Rondon, Pouliquen & Aussillous (2011, Phys. Fluids 23,
073301), reproduced with this model by Wang et al. (2017a): a dense column collapses more
slowly and runs out less far than a loose one, the dense one with a negative excess pore
pressure under it during the flow (it dilates and sucks water in), the loose one with a
positive one (it compacts and expels water). Metric and tolerance: at the last write time the
dense runout gain at most 0.6 times the loose one; the dense column's largest speed below the
loose one's; the mean basal excess pore pressure over the run (t >= 0.02 s) negative for dense,
positive for loose. Exit status 1 if one fails.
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


def export(case, pp, block, t, tag):
    csv = os.path.join(pp, f"{tag}_{block}.csv")
    subprocess.run([app("tfsphToCsv", case), "-case", case, "--block", block, "--time", repr(t),
                    "--output", csv], check=True, stdout=subprocess.DEVNULL)
    return np.genfromtxt(csv, delimiter=",", names=True)


def series(case, pp, tag, width, depth, rho_w, g):
    rows = []
    start = None
    for t in write_times(case, "soil"):
        s, w = export(case, pp, "soil", t, tag), export(case, pp, "water", t, tag)
        runout = float(s["x"].max())
        start = runout if start is None else start
        speed = float(np.sqrt(s["velocity_0"] ** 2 + s["velocity_1"] ** 2).max())
        under = (w["x"] < width) & (w["y"] < 0.02)
        excess = float((w["pressure"] - rho_w * g * (depth - w["y"]))[under].mean())
        rows.append((t, runout - start, speed, excess))
    return np.array(rows)


def main():
    case, name, pp = case_from_args(__doc__, os.path.dirname(os.path.abspath(__file__)))
    dense = os.path.join(case, "dense")
    geometry = open(os.path.join(case, "constant/geometry")).read()
    phases = open(os.path.join(case, "constant/phaseProperties")).read()
    g = abs(vector(phases, r"^\s*gravity\s*:")[1])
    rho_w = number(phases, "rho0")
    width = vector(geometry, r"name:\s*column.*?max:\s*")[0]
    depth = vector(geometry, r"name:\s*water.*?max:\s*")[1]
    loose_s = series(case, pp, "loose", width, depth, rho_w, g)
    dense_s = series(dense, pp, "dense", width, depth, rho_w, g)
    with open(os.path.join(pp, "collapse.csv"), "w") as f:
        f.write("packing,t,runout_gain,max_speed,basal_excess_pressure\n")
        for tag, rows in (("loose", loose_s), ("dense", dense_s)):
            for r in rows:
                f.write(f"{tag},{r[0]:.6g},{r[1]:.6g},{r[2]:.6g},{r[3]:.6g}\n")

    def mean_excess(rows):  # over t >= 0.02 s (a reduced run: its last write time)
        return float(rows[rows[:, 0] >= min(0.02, rows[-1, 0]) - 1e-9, 3].mean())

    ratio = dense_s[-1, 1] / loose_s[-1, 1] if loose_s[-1, 1] > 0 else np.inf
    checks = [
        ("dense runout gain <= 0.6 x loose", ratio <= 0.6, f"ratio {ratio:.2f}"),
        ("dense slower", dense_s[:, 2].max() < loose_s[:, 2].max(),
         f"largest speeds {dense_s[:, 2].max():.3g} vs {loose_s[:, 2].max():.3g} m/s"),
        ("dense basal excess pore pressure < 0", mean_excess(dense_s) < 0,
         f"{mean_excess(dense_s):+.0f} Pa"),
        ("loose basal excess pore pressure > 0", mean_excess(loose_s) > 0,
         f"{mean_excess(loose_s):+.0f} Pa"),
    ]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    for tag, rows, c in (("loose, $\\phi_{s0}$ = 0.55", loose_s, "C3"),
                         ("dense, $\\phi_{s0}$ = 0.60", dense_s, "C0")):
        a1.plot(rows[:, 0], 1e3 * rows[:, 1], "-o", ms=2, color=c, label=tag)
        a2.plot(rows[:, 0], rows[:, 3], "-o", ms=2, color=c, label=tag)
    a1.set_xlabel("t [s]")
    a1.set_ylabel("runout gain [mm]")
    a2.axhline(0, color="0.5", lw=0.8)
    a2.set_xlabel("t [s]")
    a2.set_ylabel("mean excess pore pressure under the column [Pa]")
    for a in (a1, a2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ok = all(c[1] for c in checks)
    fig.suptitle(f"{name}: dense/loose runout {ratio:.2f} (tol 0.6); basal excess pore pressure "
                 f"{mean_excess(dense_s):+.0f} Pa dense, {mean_excess(loose_s):+.0f} Pa loose",
                 fontsize=9)
    fig.tight_layout()
    png = os.path.join(pp, "collapse.png")
    fig.savefig(png, dpi=130)
    print(f"{name}: loose (phi_s0 0.55) against dense (0.60), {len(loose_s)} write times to "
          f"t = {loose_s[-1, 0]:g} s")
    for label, passed, value in checks:
        print(f"  {label}: {value} {'PASS' if passed else 'FAIL'}")
    print(f"  wrote {os.path.relpath(png)}, postProcessing/collapse.csv")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
