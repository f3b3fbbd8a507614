#!/usr/bin/python3
"""Submerged collapse 2D: runout error against wall time, and particle-steps/s, at two resolutions.

    benchmarks/submergedCollapse2D.py [--dx 0.01,0.005] [--ref-dx 0.0025] [--end-time 0.2]
                                      [--repeats 3] [--config 2p] [--out benchmarks/results/submergedCollapse2D]

Copies tutorials/submergedCollapse2D (a 5 cm soil column under water, coupled by twoFluidMixture)
into scratch cases under benchmarks/runs/sc/, loose (phi_s0 = 0.55, the tutorial) and dense
(phi_s0 = 0.60, rho0 = 1620 kg/m^3, as its Allrun makes dense/), and changes only
particleSpacing and endTime = writeInterval (writes at t = 0 and at the end only). Runs every
benchmark dx REPEATS times (interleaved) and the reference dx once, each packing, with tfsphSolver
(CONFIG as in damBreak2D.py: 2p = 2 threads, OMP_WAIT_POLICY=passive). Per run: particles,
steps, solver wall time of the time loop (its End line), particle-steps/s, the 1-min load
average before the run and the CPUs other processes kept busy during it, and the runout gain as
the tutorial's plot.py measures it (the farthest soil particle's x at the end minus at t = 0,
tfsphToCsv). The finest run is the reference: the error of a benchmark dx is
|gain - gain_ref| / gain_ref per packing, and the same for the dense/loose ratio of the gains.
Writes <out>.csv (medians per dx and packing), <out>_runs.csv (every run), <out>.md and <out>.png.
"""
import argparse
import csv
import os
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import LogFormatter  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import damBreak2D as h  # noqa: E402  (set_key, solver_run, child_env, write_csv, fmt_table, ...)
from granularCollapse2D import snapshot_build  # noqa: E402  (tfsphSolver, tfsphToCsv, libtfsph)

ROOT = HERE.parent
TUTORIAL = ROOT / "tutorials" / "submergedCollapse2D"
PACKINGS = {"loose": ("0.55", "1485"), "dense": ("0.60", "1620")}  # phi0 [-], rho0 = phi0 x 2700 [kg/m^3]


def make_case(dst, dx, packing, end_time):
    """Copy of the tutorial at spacing dx with the packing's phi0 and rho0."""
    shutil.rmtree(dst, ignore_errors=True)
    for sub in ("system", "constant"):
        shutil.copytree(TUTORIAL / sub, dst / sub)
    h.set_key(dst / "constant" / "geometry", "particleSpacing", f"{dx:g}")
    h.set_key(dst / "system" / "controlDict", "endTime", f"{end_time:g}")
    h.set_key(dst / "system" / "controlDict", "writeInterval", f"{end_time:g}")
    props = dst / "constant" / "phaseProperties"
    text = props.read_text()
    phi0, rho0 = PACKINGS[packing]
    for key, loose, value in (("phi0", PACKINGS["loose"][0], phi0), ("rho0", PACKINGS["loose"][1], rho0)):
        text, n = re.subn(rf"^(\s+{key}:) {loose}\b", rf"\g<1> {value}", text, count=1, flags=re.M)
        if n != 1:
            sys.exit(f"{TUTORIAL}/constant/phaseProperties: no soil '{key}: {loose}'; update this script")
    props.write_text(text)
    return dst


def soil_front(bindir, case, t=None):
    """Largest x of the soil at write time t (default: the last)."""
    out = case / "postProcessing" / f"soil_{'last' if t is None else t}.csv"
    out.parent.mkdir(exist_ok=True)
    cmd = [str(bindir / "tfsphToCsv"), "-case", str(case), "--block", "soil", "--output", str(out)]
    subprocess.run(cmd + ([] if t is None else ["--time", repr(t)]), env=h.child_env(bindir), check=True,
                   stdout=subprocess.DEVNULL)
    with open(out) as f:
        return max(float(r["x"]) for r in csv.DictReader(f))


def run(args, case, dx, packing, role, repeat):
    r = h.solver_run(args.bindir, case, args.config)
    gain = soil_front(args.bindir, case) - soil_front(args.bindir, case, 0.0)
    r.update({"dx": dx, "packing": packing, "role": role, "repeat": repeat, "runout_gain_m": gain})
    print(f"  {role} dx {dx:g} {packing}: N {r['particles']} {r['steps']} steps {r['solver_wall_s']:.1f} s "
          f"{r['particle_steps_per_s']:.3g} particle-steps/s, gain {1e3 * gain:.2f} mm, load1 "
          f"{r['load1_before']:.1f}, others {r['others_cpus_during']:.2f} CPUs", flush=True)
    return r


def summarize(runs):
    """Medians per (dx, packing), with the errors against the reference dx."""
    rows = []
    for dx in sorted({r["dx"] for r in runs}, reverse=True):
        for packing in PACKINGS:
            sel = [r for r in runs if r["dx"] == dx and r["packing"] == packing]
            wall, rate = [r["solver_wall_s"] for r in sel], [r["particle_steps_per_s"] for r in sel]
            rows.append({"dx": dx, "packing": packing, "role": sel[0]["role"], "particles": sel[0]["particles"],
                         "steps": sel[0]["steps"], "runs": len(sel), "wall_s": statistics.median(wall),
                         "wall_min_s": min(wall), "wall_max_s": max(wall),
                         "particle_steps_per_s": statistics.median(rate), "rate_min": min(rate), "rate_max": max(rate),
                         "runout_gain_m": statistics.median(r["runout_gain_m"] for r in sel),
                         "gain_spread_m": max(r["runout_gain_m"] for r in sel) - min(r["runout_gain_m"] for r in sel),
                         "load1": statistics.median(r["load1_before"] for r in sel),
                         "others_cpus": statistics.median(r["others_cpus_during"] for r in sel)})
    get = {(r["dx"], r["packing"]): r for r in rows}
    ref_dx = min(get)[0]
    ref_ratio = get[(ref_dx, "dense")]["runout_gain_m"] / get[(ref_dx, "loose")]["runout_gain_m"]
    for r in rows:
        ref, ratio = get[(ref_dx, r["packing"])], get[(r["dx"], "dense")]["runout_gain_m"] / get[(r["dx"], "loose")]["runout_gain_m"]
        r["runout_error"] = abs(r["runout_gain_m"] - ref["runout_gain_m"]) / ref["runout_gain_m"]
        r["dense_loose_ratio"], r["ratio_error"] = ratio, abs(ratio - ref_ratio) / ref_ratio
    return rows


def write_markdown(path, args, info, rows, load_start, load_end, total_s):
    lines = [
        "# submergedCollapse2D benchmark results", "",
        f"Generated by `benchmarks/submergedCollapse2D.py` on {info['date']}; {info['cpu']}, {info['cpus']} CPUs; "
        f"commit {info['commit']}, build of {info['build']}; {h.config_label(args.config)}; end time "
        f"{args.end_time:g} s (the tutorial runs to 0.6 s). Load average (1, 5, 15 min) "
        f"{', '.join(f'{x:.2f}' for x in load_start)} at the start, {', '.join(f'{x:.2f}' for x in load_end)} "
        f"at the end; the benchmark took {total_s / 60:.1f} min. **The machine is shared with other "
        f"jobs: timings are noisy** (columns load1, before each run, and others, the CPUs other "
        f"processes kept busy during it).", "",
        "Runout gain = the farthest soil particle's x at the end minus at t = 0 (as the tutorial's "
        f"plot.py). The dx = {min(r['dx'] for r in rows):g} m runs are the reference: error = "
        "|gain − gain_ref| / gain_ref, ratio error the same for the dense/loose ratio of the gains.", "",
        h.fmt_table(["dx [mm]", "packing", "role", "N", "steps", "runs", "wall [s] (min-max)",
                     "particle-steps/s (min-max)", "runout gain [mm]", "error [%]", "dense/loose",
                     "ratio error [%]", "load1", "others [CPUs]"],
                    [[f"{1e3 * r['dx']:g}", r["packing"], r["role"], r["particles"], r["steps"],
                      f"median of {r['runs']}" if r["runs"] > 1 else "single run",
                      f"{r['wall_s']:.1f} ({r['wall_min_s']:.1f}-{r['wall_max_s']:.1f})",
                      f"{r['particle_steps_per_s']:.3g} ({r['rate_min']:.3g}-{r['rate_max']:.3g})",
                      f"{1e3 * r['runout_gain_m']:.2f}", f"{100 * r['runout_error']:.1f}",
                      f"{r['dense_loose_ratio']:.3f}", f"{100 * r['ratio_error']:.1f}",
                      f"{r['load1']:.2f}", f"{r['others_cpus']:.2f}"] for r in rows]), ""]
    if any(r["gain_spread_m"] > 0 for r in rows):
        lines += ["The runout gain differed between repeats (largest spread "
                  f"{1e3 * max(r['gain_spread_m'] for r in rows):.3g} mm); the median is shown.", ""]
    path.write_text("\n".join(lines))


def plot(path, args, rows):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    bench = [r for r in rows if r["role"] == "benchmark"]
    for packing, c in (("loose", "C3"), ("dense", "C0")):
        sel = [r for r in bench if r["packing"] == packing]
        a1.plot([r["wall_s"] for r in sel], [100 * r["runout_error"] for r in sel], "-o", color=c,
                label=f"{packing}, φ_s0 = {PACKINGS[packing][0]}")
        for r in sel:
            a1.annotate(f"dx = {1e3 * r['dx']:g} mm", (r["wall_s"], 100 * r["runout_error"]),
                        textcoords="offset points", xytext=(5, 3), fontsize=7)
    a1.set_xscale("log")
    a1.set_yscale("log")
    for axis in (a1.xaxis, a1.yaxis):  # plain numbers, minor ticks labelled within a decade
        axis.set_major_formatter(LogFormatter(labelOnlyBase=False))
        axis.set_minor_formatter(LogFormatter(labelOnlyBase=False, minor_thresholds=(2, 0.5)))
    a1.set_xlabel(f"solver wall time to t = {args.end_time:g} s [s]")
    a1.set_ylabel(f"runout gain error vs dx = {1e3 * min(r['dx'] for r in rows):g} mm [%]")
    dxs = sorted({r["dx"] for r in rows}, reverse=True)
    width = 0.38
    for j, (packing, c) in enumerate((("loose", "C3"), ("dense", "C0"))):
        sel = [next(r for r in rows if r["dx"] == dx and r["packing"] == packing) for dx in dxs]
        med = [r["particle_steps_per_s"] for r in sel]
        a2.bar([i + (j - 0.5) * width for i in range(len(dxs))], med, width, color=c, label=packing,
               yerr=[[m - r["rate_min"] for m, r in zip(med, sel)], [r["rate_max"] - m for m, r in zip(med, sel)]],
               capsize=3)
    a2.set_xticks(range(len(dxs)))
    first = {dx: next(r for r in rows if r["dx"] == dx) for dx in dxs}
    a2.set_xticklabels([f"dx = {1e3 * dx:g} mm, N = {first[dx]['particles']}\n"
                        f"{'median of %d runs' % first[dx]['runs'] if first[dx]['runs'] > 1 else 'single run'}"
                        for dx in dxs], fontsize=8)
    a2.set_ylabel("particle-steps/s (median, bars min-max)")
    for a in (a1, a2):
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=8)
    fig.suptitle(f"submergedCollapse2D to t = {args.end_time:g} s, {h.config_label(args.config)}, shared "
                 f"machine (load1 {statistics.median(r['load1'] for r in rows):.1f})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--dx", default="0.01,0.005", help="benchmark particle spacings [m]")
    ap.add_argument("--ref-dx", type=float, default=0.0025, help="spacing of the reference runs [m]")
    ap.add_argument("--end-time", type=float, default=0.2, help="endTime of every run [s]")
    ap.add_argument("--repeats", type=int, default=3, help="runs of each benchmark dx (the reference runs once)")
    ap.add_argument("--config", default="2p", help="threads, p = OMP_WAIT_POLICY=passive")
    ap.add_argument("--out", default=str(HERE / "results" / "submergedCollapse2D"))
    args = ap.parse_args()
    t0, load_start = time.time(), os.getloadavg()
    work = HERE / "runs" / "sc"
    args.bindir = work / "bin"
    info = dict(h.machine_info(), build=snapshot_build(Path(args.build), args.bindir))
    dxs = [float(x) for x in args.dx.split(",")]
    cases = {(dx, p): make_case(work / f"dx{dx:g}_{p}", dx, p, args.end_time) for dx in dxs + [args.ref_dx]
             for p in PACKINGS}
    runs = [run(args, cases[(dx, p)], dx, p, "benchmark", k)
            for k in range(args.repeats) for dx in dxs for p in PACKINGS]
    runs += [run(args, cases[(args.ref_dx, p)], args.ref_dx, p, "reference", 0) for p in PACKINGS]
    rows = summarize(runs)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    h.write_csv(out.with_name(out.name + "_runs.csv"), runs)
    h.write_csv(out.with_name(out.name + ".csv"), rows)
    write_markdown(out.with_name(out.name + ".md"), args, info, rows, load_start, os.getloadavg(), time.time() - t0)
    plot(out.with_name(out.name + ".png"), args, rows)
    print(out.with_name(out.name + ".md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
