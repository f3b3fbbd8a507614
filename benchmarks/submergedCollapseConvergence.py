#!/usr/bin/python3
"""Submerged collapse 2D: does the runout converge? Three spacings, loose and dense, to 0.6 s.

    benchmarks/submergedCollapseConvergence.py [--dx 0.01,0.005,0.0025] [--end-time 0.6]
        [--write-interval 0.1] [--config 2p] [--reuse] [--kernel-gradient-correction]
        [--packings loose,dense] [--edit 'FILE|PATTERN|VALUE' ...] [--tag NAME]
        [--out benchmarks/results/submergedCollapseConvergence]

Copies tutorials/submergedCollapse2D loose (phi_s0 = 0.55) and dense (0.60) at each spacing, as
benchmarks/submergedCollapse2D.py does, and runs each once to END_TIME (the tutorial's 0.6 s),
writing every WRITE_INTERVAL (with --kernel-gradient-correction, the soil's
phases.soil.kernelGradientCorrection of system/sphSchemes set to true). At every write time it measures, from the soil particles
(tfsphToCsv), four runouts of the column (H0 = W0 = 0.05 m) beyond its start:
  - gain: the farthest soil particle's x minus its x at t = 0 (the tutorial's metric), which a
    thin tail of single particles sets;
  - toe: the largest x where the soil is at least TOE_THICKNESS thick (thickness = the soil area
    in a vertical strip dx wide, over dx: count x dx), minus the same at t = 0;
  - centroid: the shift of the soil's centre of mass in x (every particle of a case has the same
    mass);
  - top: the fall of the column's top at the wall (the highest particle within 0.01 m of it);
and, over each write interval, the width of the zone that holds half the soil's plastic shear
(band_width: a shear band's or a basal sheet's thickness), and the soil's mean effective
pressure p' at each write time (pressure_Pa, of meanStress: how far the skeleton has liquefied).
For each metric and packing at END_TIME the table gives the values per dx, the differences of
successive spacings and the observed order log2(|d1| / |d2|) where both differences are above
round-off. Writes <out>.csv (every write time and run), <out>.md and <out>.png.

--edit changes every copied case before it runs (a variant of the tutorial, to find what sets the
runout's dependence on dx): FILE is relative to the case, PATTERN a regular expression that must
match once in it, VALUE its replacement; repeatable. --tag names the variant's run folder
(benchmarks/runs/scc_<tag>).
"""
import argparse
import csv
import math
import subprocess
import sys
import time
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import damBreak2D as h  # noqa: E402  (set_key, solver_run, child_env, write_csv, machine_info)
from granularCollapse2D import snapshot_build  # noqa: E402
from submergedCollapse2D import PACKINGS, make_case  # noqa: E402

TOE_THICKNESS = 0.015  # [m], 0.3 H0: resolved by two rows at dx = 10 mm
METRICS = ("gain", "toe", "centroid", "top")


def soil(bindir, case, t):
    """The soil particles at write time t: x, y, id, plasticStrain and meanStress of each."""
    out = case / "postProcessing" / f"soil_{t:g}.csv"
    out.parent.mkdir(exist_ok=True)
    cmd = [str(bindir / "tfsphToCsv"), "-case", str(case), "--block", "soil", "--output", str(out),
           "--time", repr(t)]
    subprocess.run(cmd, env=h.child_env(bindir), check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return [{"x": float(r["x"]), "y": float(r["y"]), "id": int(float(r["id"])),
                 "plastic": float(r["plasticStrain"]), "p": float(r["meanStress"])}
                for r in csv.DictReader(f)]


def band_width(before, after, dx):
    """Width of the zone that holds half the plastic shear of the interval: the particles of the
    largest increments of plasticStrain that sum to half of all of them, their area (count dx^2)
    over their length along the band (sqrt(12 var) along their principal axis); nan without
    plastic flow."""
    start = {r["id"]: r["plastic"] for r in before}
    inc = sorted(((r["plastic"] - start[r["id"]], r["x"], r["y"]) for r in after if r["id"] in start),
                 reverse=True)
    total = sum(max(d, 0.0) for d, _, _ in inc)
    if total <= 0:
        return float("nan")
    held, zone = 0.0, []
    for d, x, y in inc:
        if held >= 0.5 * total:
            break
        held += d
        zone.append((x, y))
    if len(zone) < 3:
        return float("nan")
    length = math.sqrt(12.0 * np.linalg.eigvalsh(np.cov(np.array(zone).T))[-1])
    return len(zone) * dx * dx / length


def toe(points, dx):
    """Largest x (on a 0.1 dx grid) whose strip of width dx holds soil TOE_THICKNESS thick."""
    xs = sorted(p[0] for p in points)
    best, x, step = 0.0, 0.0, 0.1 * dx
    lo = hi = 0
    while x <= xs[-1] + dx:
        while lo < len(xs) and xs[lo] < x - 0.5 * dx:
            lo += 1
        while hi < len(xs) and xs[hi] < x + 0.5 * dx:
            hi += 1
        if (hi - lo) * dx >= TOE_THICKNESS:
            best = x
        x += step
    return best


def measures(particles, dx):
    points = [(r["x"], r["y"]) for r in particles]
    near_wall = [y for x, y in points if x < 0.01]
    return {"gain": max(x for x, _ in points), "toe": toe(points, dx),
            "centroid": sum(x for x, _ in points) / len(points), "top": -max(near_wall)}


def correct_kernel_gradient(case):
    """The soil's velocity gradient with the kernel gradient correction (system/sphSchemes)."""
    schemes = case / "system" / "sphSchemes"
    text = schemes.read_text()
    if "\n  soil:\n" not in text:
        sys.exit(f"{schemes}: no 'soil:' entry under 'phases:'; update this script")
    schemes.write_text(text.replace("\n  soil:\n", "\n  soil:\n    kernelGradientCorrection: true\n", 1))


def run_case(args, case, dx, packing):
    log = case / "log.tfsphSolver"
    if args.reuse and log.exists() and h.RE_END.search(log.read_text()):
        text = log.read_text()  # the finished run's own numbers
        end = h.RE_END.search(text)
        r = {"solver_wall_s": float(end.group(3)), "steps": int(end.group(2)),
             "particles": int(h.RE_TOTAL.search(text).group(1))}
    else:
        r = h.solver_run(args.bindir, case, args.config)
    before = soil(args.bindir, case, 0.0)
    start = measures(before, dx)
    rows = []
    n = round(args.end_time / args.write_interval)
    for k in range(1, n + 1):
        t = round(k * args.write_interval, 10)
        now = soil(args.bindir, case, t)
        m = measures(now, dx)
        row = {"dx": dx, "packing": packing, "t": t, "particles": r["particles"], "steps": r["steps"],
               "solver_wall_s": r["solver_wall_s"]}
        row.update({f"{k}_m": m[k] - start[k] for k in METRICS})
        row["band_m"] = band_width(before, now, dx)
        row["pressure_Pa"] = sum(q["p"] for q in now) / len(now)  # equal masses
        rows.append(row)
        before = now
    last = rows[-1]
    print(f"  dx {dx:g} {packing}: {r['steps']} steps, {r['solver_wall_s']:.1f} s; at {last['t']:g} s "
          + ", ".join(f"{k} {1e3 * last[k + '_m']:.2f} mm" for k in METRICS), flush=True)
    return rows


def convergence(rows, dxs, end):
    """Per metric and packing at t = end: values by dx (coarse first), differences, order."""
    out = []
    for packing in sorted({r["packing"] for r in rows}, key=list(PACKINGS).index):
        for k in METRICS:
            v = [next(r[f"{k}_m"] for r in rows if r["dx"] == dx and r["packing"] == packing
                      and abs(r["t"] - end) < 1e-9) for dx in dxs]
            d = [v[i + 1] - v[i] for i in range(len(v) - 1)]
            order = (math.log2(abs(d[-2]) / abs(d[-1])) if len(d) >= 2 and abs(d[-1]) > 1e-7
                     and abs(d[-2]) > 1e-7 else float("nan"))
            out.append({"packing": packing, "metric": k, "values": v, "differences": d, "order": order})
    return out


def per_time_table(title, when, key, packings, dxs, times, rows, cell):
    """Markdown lines of `key` per packing and spacing (rows) and write time (columns)."""
    lines = ["", title, "", "| packing | dx [mm] | " + " | ".join(f"{when} {t:g} s" for t in times)
             + " |", "|---|---:|" + "---:|" * len(times)]
    for p in packings:
        for dx in dxs:
            values = [next(r[key] for r in rows if r["dx"] == dx and r["packing"] == p
                           and abs(r["t"] - t) < 1e-9) for t in times]
            lines.append(f"| {p} | {1e3 * dx:g} | " + " | ".join(cell(v, dx) for v in values) + " |")
    return lines


def write_markdown(path, args, info, dxs, conv, rows, total_s):
    dx_head = " | ".join(f"dx = {1e3 * dx:g} mm" for dx in dxs)
    diff_head = " | ".join(f"{1e3 * a:g}→{1e3 * b:g}" for a, b in zip(dxs, dxs[1:]))
    lines = [f"# Submerged collapse: runout against resolution, t = {args.end_time:g} s", "",
             f"Machine: {info.get('cpu', '?')}; build {info.get('build', '?')}; config {args.config}; "
             f"{total_s / 60:.1f} min in all; kernel gradient correction of the soil "
             f"{'on' if args.kernel_gradient_correction else 'off'}; edits: "
             f"{'; '.join(f'`{e}`' for e in args.edit) or 'none'}. Runouts in mm beyond the start "
             "(see the script's docstring).", "",
             f"| packing | metric | {dx_head} | differences {diff_head} | observed order | "
             "two finest differ by |",
             "|---|---|" + "---:|" * len(dxs) + "---:|" * (len(dxs) - 1) + "---:|---:|"]
    for c in conv:
        vals = " | ".join(f"{1e3 * v:.2f}" for v in c["values"])
        diffs = " | ".join(f"{1e3 * d:+.2f}" for d in c["differences"])
        order = "–" if math.isnan(c["order"]) else f"{c['order']:.2f}"
        finest = (f"{100 * abs(c['differences'][-1] / c['values'][-1]):.0f} %"
                  if c["differences"] and abs(c["values"][-1]) > 1e-7 else "–")
        lines.append(f"| {c['packing']} | {c['metric']} | {vals} | {diffs} | {order} | {finest} |")
    times = sorted({r["t"] for r in rows})
    lines += ["", "Observed order of the centre of mass at each write time (the three finest "
              "spacings):", "", "| packing | " + " | ".join(f"t = {t:g} s" for t in times) + " |",
              "|---|" + "---:|" * len(times)]
    for p in args.packings:
        orders = [convergence(rows, dxs, t) for t in times]
        cells = [next(c["order"] for c in o if c["packing"] == p and c["metric"] == "centroid")
                 for o in orders]
        lines.append(f"| {p} | " + " | ".join("–" if math.isnan(o) else f"{o:.2f}" for o in cells)
                     + " |")
    lines += per_time_table(
        "Width of the zone that holds half the plastic shear of each write interval (mm, and in "
        "spacings; `band_width`):", "until", "band_m", args.packings, dxs, times, rows,
        lambda w, dx: "–" if math.isnan(w) else f"{1e3 * w:.1f} ({w / dx:.1f})")
    lines += per_time_table(
        "Mean effective pressure p' of the soil (`meanStress`, Pa; a liquefied skeleton has none "
        "left):", "t =", "pressure_Pa", args.packings, dxs, times, rows, lambda c, dx: f"{c:.0f}")
    lines += ["", "| dx [mm] | packing | particles | steps | solver wall [s] |", "|---:|---|---:|---:|---:|"]
    for dx in dxs:
        for p in args.packings:
            r = next(r for r in rows if r["dx"] == dx and r["packing"] == p)
            lines.append(f"| {1e3 * dx:g} | {p} | {r['particles']} | {r['steps']} | {r['solver_wall_s']:.1f} |")
    path.write_text("\n".join(lines) + "\n")


def plot(path, args, dxs, rows):
    fig, axes = plt.subplots(1, len(METRICS), figsize=(4.2 * len(METRICS), 3.8))
    for ax, k in zip(axes, METRICS):
        for dx, colour in zip(dxs, ("tab:red", "tab:orange", "tab:blue", "tab:green")):
            for p, style in zip(PACKINGS, ("-", "--")):
                if p not in args.packings:
                    continue
                sel = [r for r in rows if r["dx"] == dx and r["packing"] == p]
                ax.plot([0] + [r["t"] for r in sel], [0] + [1e3 * r[f"{k}_m"] for r in sel], style, color=colour,
                        marker="o", ms=3, label=f"{p}, dx {1e3 * dx:g} mm")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"{k} [mm]")
        ax.set_title({"gain": "farthest particle", "toe": f"toe at {1e3 * TOE_THICKNESS:g} mm thickness",
                      "centroid": "centre of mass", "top": "fall of the top at the wall"}[k])
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(HERE.parent / "build"))
    ap.add_argument("--dx", default="0.01,0.005,0.0025", help="particle spacings, coarse first [m]")
    ap.add_argument("--end-time", type=float, default=0.6, help="endTime of every run [s]")
    ap.add_argument("--write-interval", type=float, default=0.1, help="[s]")
    ap.add_argument("--config", default="2p", help="threads, p = OMP_WAIT_POLICY=passive")
    ap.add_argument("--reuse", action="store_true", help="measure finished runs again without rerunning them")
    ap.add_argument("--kernel-gradient-correction", action="store_true",
                    help="run the soil with phases.soil.kernelGradientCorrection: true")
    ap.add_argument("--packings", default=",".join(PACKINGS), help="comma-separated, of " + ", ".join(PACKINGS))
    ap.add_argument("--edit", action="append", default=[], metavar="FILE|PATTERN|VALUE",
                    help="a regular-expression edit of every copied case (repeatable)")
    ap.add_argument("--tag", default="", help="the variant's name: runs in benchmarks/runs/scc_<tag>")
    ap.add_argument("--out", default=str(HERE / "results" / "submergedCollapseConvergence"))
    args = ap.parse_args()
    args.packings = args.packings.split(",")
    if any(p not in PACKINGS for p in args.packings):
        sys.exit(f"--packings: {args.packings}; allowed: {', '.join(PACKINGS)}")
    edits = [e.split("|", 2) for e in args.edit]
    if any(len(e) != 3 for e in edits):
        sys.exit("--edit: expected 'FILE|PATTERN|VALUE'")
    t0 = time.time()
    tag = args.tag or ("kgc" if args.kernel_gradient_correction else "")
    work = HERE / "runs" / ("scc_" + tag if tag else "scc")
    args.bindir = work / "bin"
    info = dict(h.machine_info(), build=snapshot_build(Path(args.build), args.bindir))
    dxs = [float(x) for x in args.dx.split(",")]
    rows = []
    for dx in dxs:
        for p in args.packings:
            case = work / f"dx{dx:g}_{p}"
            if not (args.reuse and case.exists()):
                make_case(case, dx, p, args.end_time)
                h.set_key(case / "system" / "controlDict", "writeInterval", f"{args.write_interval:g}")
                if args.kernel_gradient_correction:
                    correct_kernel_gradient(case)
                for file, pattern, value in edits:
                    h.substitute(case / file, pattern, value)
            rows += run_case(args, case, dx, p)
    conv = convergence(rows, dxs, rows[-1]["t"])
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    h.write_csv(out.with_name(out.name + ".csv"), rows)
    write_markdown(out.with_name(out.name + ".md"), args, info, dxs, conv, rows, time.time() - t0)
    plot(out.with_name(out.name + ".png"), args, dxs, rows)
    print(out.with_name(out.name + ".md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
