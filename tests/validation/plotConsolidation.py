#!/usr/bin/python3
"""Plots the self-weight consolidation of Consolidation.SelfWeightColumnAgainstTheSeriesSolution
(tests/validation/ConsolidationTest.cpp) from the CSV files the test writes into its scratch
directory: the mid-depth excess pore pressure and the consolidation settlement against the
series solution, and the excess pore pressure profiles at the comparison times.

    /usr/bin/python3 tests/validation/plotConsolidation.py [scratch dir] [output png]

Defaults: build/tests/scratch/tfsphValidationTests/consolidation and
docs/figures/validation_consolidation.png. Needs numpy and matplotlib (the system python).
"""

import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRATCH = os.path.join(ROOT, "build/tests/scratch/tfsphValidationTests/consolidation")
OUTPUT = os.path.join(ROOT, "docs/figures/validation_consolidation.png")

# The column of the test (ConsolidationTest.cpp, Poroelastic): the same reference.
G, RHO_W, RHO_S, PHI, C0 = 9.81, 1000.0, 2700.0, 0.6, 20.0
E, NU, HS, HW, K = 1.0e6, 0.3, 0.3, 0.36, 2e-3
MV = (1 + NU) * (1 - 2 * NU) / (E * (1 - NU))
P_MID = RHO_W * C0**2 * math.expm1(G * (HW - 0.5 * HS) / C0**2)
RHO_T = RHO_W + P_MID / C0**2
KW = RHO_T * C0**2
B = MV / (MV + (1 - PHI) / KW)
CV = K / (RHO_T * G * (MV + (1 - PHI) / KW))
GAMMA = PHI * (RHO_S - RHO_T) * G
U0 = B * GAMMA * 0.5 * HS
S1 = B * MV * GAMMA * HS**2 / 2


def excess(z, t):
    T = CV * t / HS**2
    u = 0.0
    for n in range(400):
        m = (2 * n + 1) * math.pi / 2
        u += 2 * B * GAMMA * HS / m**2 * math.cos(m * z / HS) * math.exp(-(m**2) * T)
    return u


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    scratch = sys.argv[1] if len(sys.argv) > 1 else SCRATCH
    output = sys.argv[2] if len(sys.argv) > 2 else OUTPUT
    h = read(os.path.join(scratch, "consolidation.csv"))
    p = read(os.path.join(scratch, "profiles.csv"))
    T = [CV * t / HS**2 for t in h["t"]]

    fig, ax = plt.subplots(1, 3, figsize=(13.5, 4.2))
    ax[0].plot(T, [u / U0 for u in h["u"]], color="tab:blue", lw=1,
               label="SPH (water within dx of H/2)")
    ax[0].plot(T, [u / U0 for u in h["uSeries"]], color="k", lw=1.5, ls="--", label="series")
    ax[0].set_xlabel("T = c_v t / H²")
    ax[0].set_ylabel("u(H/2) / (B Δσ(H/2))")
    ax[0].set_ylim(0, 1.05)
    ax[0].legend()
    ax[0].set_title("excess pore pressure at mid-depth")

    ax[1].plot(T, [s / S1 for s in h["s"]], color="tab:red", lw=1, label="SPH (top row of soil)")
    ax[1].plot(T, [s / S1 for s in h["sSeries"]], color="k", lw=1.5, ls="--", label="series")
    ax[1].set_xlabel("T = c_v t / H²")
    ax[1].set_ylabel("(s − s(0+)) / (B s_final)")
    ax[1].set_ylim(0, 1.05)
    ax[1].legend(loc="lower right")
    ax[1].set_title("consolidation settlement")

    times = sorted(set(p["t"]))
    colours = plt.cm.viridis([i / max(1, len(times) - 1) for i in range(len(times))])
    for t, c in zip(times, colours):
        ys = [y for y, tt in zip(p["y"], p["t"]) if tt == t]
        us = [u for u, tt in zip(p["u"], p["t"]) if tt == t]
        ax[2].plot([u / U0 for u in us], [y / HS for y in ys], ".", color=c, ms=4)
        zs = [HS * i / 200 for i in range(201)]
        ax[2].plot([excess(z, t) / U0 for z in zs], [z / HS for z in zs], color=c, lw=1.2,
                   label=f"T = {CV * t / HS**2:.2f}")
    ax[2].set_xlabel("u / (B Δσ(H/2))")
    ax[2].set_ylabel("z / H")
    ax[2].set_xlim(-0.8, 1.8)
    ax[2].legend(fontsize=8)
    ax[2].set_title("profiles: layer means (dots), series (lines)")
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print("wrote", output)


if __name__ == "__main__":
    main()
