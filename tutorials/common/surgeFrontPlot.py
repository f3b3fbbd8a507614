#!/usr/bin/env python3
"""Dam-break surge front Z(T) against Martin & Moyce (1952), n^2 = 2 (shared by the dam-break tutorials).

Reads postProcessing/surgeFront.csv (t, x_front, T, Z; written by tfsphSurgeFront) and the RMS errors
tfsphSurgeFront printed to log.tfsphSurgeFront, recomputes them as a check, and writes
postProcessing/surgeFrontComparison.csv and postProcessing/surgeFront.png.

Metric (tests/data/damBreak_MartinMoyce1952_n2.csv): RMS of (Z_sim - Z_exp) / Z_exp over the
experimental points with 0.84 <= T <= 3.0. Tolerance: <= 10 % with no time shift, <= 5 % with the
best global shift |dT| <= 0.3 (the experiment's gate-opening delay). Exit status 1 if either fails.
"""
import argparse
import os
import re
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

T_MIN, T_MAX, MAX_SHIFT = 0.84, 3.0, 0.3
TOL_NO_SHIFT, TOL_SHIFTED = 0.10, 0.05


def read_experiment(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#") or line.startswith("T,"):
                continue
            rows.append([float(v) for v in line.split(",")])
    return np.array(rows)


def rms(Ts, Zs, exp, shift):
    sel = (exp[:, 0] >= T_MIN) & (exp[:, 0] <= T_MAX)
    Te, Ze = exp[sel, 0], exp[sel, 1]
    Tq = Te - shift
    if Tq.min() < Ts[0] or Tq.max() > Ts[-1]:
        return np.inf, len(Te)
    z = np.interp(Tq, Ts, Zs)
    return float(np.sqrt(np.mean(((z - Ze) / Ze) ** 2))), len(Te)


def score(Ts, Zs, exp):
    """Same definition as tfsph::scoreFront: shifts on a grid of 241 values in [-0.3, 0.3]."""
    no_shift, n = rms(Ts, Zs, exp, 0.0)
    best, best_shift = no_shift, 0.0
    for k in range(-120, 121):
        s = MAX_SHIFT * k / 120
        r, _ = rms(Ts, Zs, exp, s)
        if r < best:
            best, best_shift = r, s
    return no_shift, best, best_shift, n


def read_log(path):
    """RMS errors as printed by tfsphSurgeFront, or None when the log is missing."""
    if not os.path.exists(path):
        return None
    text = open(path).read()
    m = re.search(r"RMS relative error ([0-9.]+) % with no shift, ([0-9.]+) % with shift "
                  r"dT = ([-0-9.]+) \((\d+) points", text)
    if not m:
        return None
    return float(m.group(1)) / 100, float(m.group(2)) / 100, float(m.group(3)), int(m.group(4))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    data = os.path.join(os.environ.get("TFSPH_DATA", ""), "damBreak_MartinMoyce1952_n2.csv")
    ap.add_argument("--data", default=data,
                    help="the Martin & Moyce T,Z table (default: $TFSPH_DATA/damBreak_MartinMoyce1952_n2.csv)")
    ap.add_argument("--case", default=os.getcwd(), help="case directory (default: the current one)")
    args = ap.parse_args()
    case = os.path.basename(os.path.abspath(args.case))
    pp = os.path.join(args.case, "postProcessing")

    sim = np.genfromtxt(os.path.join(pp, "surgeFront.csv"), delimiter=",", names=True)
    Ts, Zs = np.atleast_1d(sim["T"]), np.atleast_1d(sim["Z"])
    exp = read_experiment(args.data)

    no_shift, shifted, shift, n = score(Ts, Zs, exp)
    logged = read_log(os.path.join(args.case, "log.tfsphSurgeFront"))
    if logged is not None:
        ln, ls, lshift, lpts = logged
        if abs(ln - no_shift) > 1e-3 or abs(ls - shifted) > 1e-3 or lpts != n:
            print(f"warning: tfsphSurgeFront reported {100*ln:.2f} % / {100*ls:.2f} % ({lpts} points), "
                  f"recomputed {100*no_shift:.2f} % / {100*shifted:.2f} % ({n} points)")
        no_shift, shifted, shift, n = ln, ls, lshift, lpts
        source = "tfsphSurgeFront"
    else:
        source = "plot.py (no log.tfsphSurgeFront)"

    # comparison table at the experimental times
    z_sim = np.interp(exp[:, 0], Ts, Zs, left=np.nan, right=np.nan)
    z_shift = np.interp(exp[:, 0] - shift, Ts, Zs, left=np.nan, right=np.nan)
    in_metric = (exp[:, 0] >= T_MIN) & (exp[:, 0] <= T_MAX)
    with open(os.path.join(pp, "surgeFrontComparison.csv"), "w") as f:
        f.write("T,Z_exp,Z_sim,Z_sim_shifted,rel_err,rel_err_shifted,in_metric\n")
        for k in range(len(exp)):
            f.write(f"{exp[k,0]:.4g},{exp[k,1]:.4g},{z_sim[k]:.5g},{z_shift[k]:.5g},"
                    f"{(z_sim[k]-exp[k,1])/exp[k,1]:.4g},{(z_shift[k]-exp[k,1])/exp[k,1]:.4g},"
                    f"{int(in_metric[k])}\n")

    ok = no_shift <= TOL_NO_SHIFT and shifted <= TOL_SHIFTED
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    ax.axvspan(T_MIN, T_MAX, color="0.93", zorder=0, label=f"metric window {T_MIN} <= T <= {T_MAX}")
    ax.plot(Ts, Zs, "-", color="C0", label=f"tfsph, RMS {100*no_shift:.2f} % (no shift)")
    ax.plot(Ts + shift, Zs, "--", color="C0", alpha=0.6,
            label=f"tfsph shifted by dT = {shift:+.3f}, RMS {100*shifted:.2f} %")
    ax.plot(exp[:, 0], exp[:, 1], "ks", mfc="none", label="Martin & Moyce (1952), n$^2$ = 2")
    ax.set_xlabel(r"$T = t\,\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x_{front}/a$")
    ax.set_xlim(0, max(3.5, Ts[-1]))
    ax.set_ylim(1, None)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(f"{case}: surge front, RMS {100*no_shift:.2f} % (tol 10 %), "
                 f"shifted {100*shifted:.2f} % (tol 5 %)", fontsize=9)
    fig.tight_layout()
    png = os.path.join(pp, "surgeFront.png")
    fig.savefig(png, dpi=130)

    print(f"{case}: surge front vs Martin & Moyce (1952), {n} points in {T_MIN} <= T <= {T_MAX} "
          f"(errors from {source})")
    print(f"  RMS no shift {100*no_shift:.2f} % (tolerance {100*TOL_NO_SHIFT:.0f} %) "
          f"{'PASS' if no_shift <= TOL_NO_SHIFT else 'FAIL'}")
    print(f"  RMS shifted  {100*shifted:.2f} % at dT = {shift:+.3f} (tolerance {100*TOL_SHIFTED:.0f} %) "
          f"{'PASS' if shifted <= TOL_SHIFTED else 'FAIL'}")
    print(f"  wrote {os.path.relpath(png)} and postProcessing/surgeFrontComparison.csv")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
