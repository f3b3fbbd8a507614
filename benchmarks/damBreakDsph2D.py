#!/usr/bin/python3
"""DualSPHysics's 2D dam break (benchmarks/damBreakDsph2D): surge-front accuracy against cost.

For each particle spacing dp (0.02, 0.01, 0.005 m by default) and kernel (WendlandC2,
CubicSpline) it runs the case to endTime 0.7 s (T = t sqrt(2 g / a) = 3.1, a = 1 m) with Verlet
and 2 threads, then scores the front with tfsphSurgeFront --width 1 against Martin & Moyce
(1952), n^2 = 2, and records solver wall time, steps, N and the RMS front errors. With
--baseline-build the same runs are made with a second build (the "at present" column of the
accuracy comparison). Each finished run is appended to the CSV at once, so that a long series
can be stopped and resumed (--skip-done) and plotted from what is there (--plot-only).

Outputs: benchmarks/results/damBreakDsph2D_accuracy.csv, docs/figures/damBreakDsph2D_accuracy_vs_time.png.
"""

import argparse
import csv
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import damBreak2D as db  # noqa: E402
import bench  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
RESULTS = HERE / "results" / "damBreakDsph2D_accuracy.csv"
FIGURE = ROOT / "docs" / "figures" / "damBreakDsph2D_accuracy_vs_time.png"
FIELDS = ["build", "kernel", "dp", "integrator", "threads", "particles", "steps", "wall_s",
          "particle_steps_per_s", "rms_noshift_pct", "rms_shift_pct", "shift_dT", "points",
          "others_cpus"]


def run_accuracy(bindir, build, kernel, dp, integrator, threads, end_time, write_interval):
    case = bench.make_case(HERE / "runs" / "accuracy" / f"{build}_{kernel}_dp{dp}_{integrator}",
                           "damBreakDsph2D", dp, integrator, end_time, kernel)
    db.set_key(case / "system" / "controlDict", "writeInterval", str(write_interval))
    env = db.child_env(bindir, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="passive")
    rc, _, _, others, _ = db.run_child([str(bindir / "tfsphSolver"), "-case", str(case), "-quiet"],
                                       env, case / "stdout.tfsphSolver")
    log = (case / "log.tfsphSolver").read_text()
    m_tot, m_end = db.RE_TOTAL.search(log), db.RE_END.search(log)
    if rc != 0 or not m_end:
        sys.exit(f"tfsphSolver failed in {case}:\n{log[-2000:]}")
    cmd = [str(bindir / "tfsphSurgeFront"), "-case", str(case), "--width", "1", "--data", str(db.DATA)]
    rc = db.run_child(cmd, db.child_env(bindir), case / "stdout.tfsphSurgeFront")[0]
    m = db.RE_FRONT.search((case / "stdout.tfsphSurgeFront").read_text())
    if rc != 0 or not m:
        sys.exit(f"tfsphSurgeFront failed in {case}")
    n, steps, wall = int(m_tot.group(1)), int(m_end.group(2)), float(m_end.group(3))
    return {"build": build, "kernel": kernel, "dp": dp, "integrator": integrator, "threads": threads,
            "particles": n, "steps": steps, "wall_s": wall, "particle_steps_per_s": steps * n / wall,
            "rms_noshift_pct": float(m.group(1)), "rms_shift_pct": float(m.group(2)),
            "shift_dT": float(m.group(3)), "points": int(m.group(4)), "others_cpus": round(others, 2)}


def read_rows():
    if not RESULTS.exists():
        return []
    return list(csv.DictReader(RESULTS.open()))


def append_row(row):
    new = not RESULTS.exists()
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    with RESULTS.open("a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        if new:
            w.writeheader()
        w.writerow(row)


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    styles = {("new", "WendlandC2"): ("C0", "o"), ("new", "CubicSpline"): ("C1", "s"),
              ("baseline", "WendlandC2"): ("C2", "^"), ("baseline", "CubicSpline"): ("C3", "v")}
    for (build, kernel), (col, mk) in styles.items():
        sel = sorted((r for r in rows if r["build"] == build and r["kernel"] == kernel),
                     key=lambda r: float(r["wall_s"]))
        if not sel:
            continue
        t = [float(r["wall_s"]) for r in sel]
        label = f"{kernel} ({'this build' if build == 'new' else 'baseline build'})"
        ax.plot(t, [float(r["rms_noshift_pct"]) for r in sel], "-" + mk, color=col, label=label + ", no shift")
        ax.plot(t, [float(r["rms_shift_pct"]) for r in sel], "--" + mk, color=col, mfc="none",
                label=label + ", best shift")
        for r in sel:
            ax.annotate(f"dp {r['dp']}", (float(r["wall_s"]), float(r["rms_noshift_pct"])),
                        textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xscale("log")
    ax.set_xlabel("solver wall time to T = 3.1 [s], 2 threads")
    ax.set_ylabel("RMS front error vs Martin & Moyce [%]")
    ax.set_title("DualSPHysics 2D dam break (1 m x 2 m), Verlet: accuracy vs cost")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE, dpi=120)
    print(f"wrote {FIGURE}")


def write_table(rows):
    """The accuracy runs as a markdown table (results/damBreakDsph2D_accuracy.md)."""
    head = ["build", "kernel", "dp [m]", "N", "steps", "solver wall [s]", "particle-steps/s",
            "RMS no shift [%]", "RMS shifted [%]", "dT", "points", "others [CPUs]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---:|" * len(head)]
    for r in sorted(rows, key=lambda r: (r["kernel"], -float(r["dp"]), r["build"])):
        lines.append("| " + " | ".join([
            "this build" if r["build"] == "new" else "baseline build", r["kernel"], r["dp"],
            r["particles"], r["steps"], f"{float(r['wall_s']):.0f}",
            f"{float(r['particle_steps_per_s']) / 1e6:.2f} M", r["rms_noshift_pct"],
            r["rms_shift_pct"], r["shift_dT"], r["points"], r["others_cpus"]]) + " |")
    out = RESULTS.with_suffix(".md")
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dp", default="0.02,0.01,0.005")
    ap.add_argument("--kernels", default="WendlandC2,CubicSpline")
    ap.add_argument("--integrator", default="Verlet")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--end-time", type=float, default=0.7)
    ap.add_argument("--write-interval", type=float, default=0.01)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--baseline-build", help="also run these with a second build (before the change)")
    ap.add_argument("--baseline-dp", default="0.02,0.01", help="dp values of the baseline runs")
    ap.add_argument("--skip-done", action="store_true", help="skip runs already in the CSV")
    ap.add_argument("--plot-only", action="store_true")
    args = ap.parse_args()
    if not args.plot_only:
        bins = {"new": HERE / "runs" / "accuracy" / "bin_new"}
        db.snapshot_build(Path(args.build).resolve(), bins["new"])
        if args.baseline_build:
            bins["baseline"] = HERE / "runs" / "accuracy" / "bin_baseline"
            db.snapshot_build(Path(args.baseline_build).resolve(), bins["baseline"])
        done = {(r["build"], r["kernel"], r["dp"], r["integrator"]) for r in read_rows()}
        jobs = []
        for dp in args.dp.split(","):
            for kernel in args.kernels.split(","):
                jobs.append(("new", kernel, dp))
                if args.baseline_build and dp in args.baseline_dp.split(","):
                    jobs.append(("baseline", kernel, dp))
        for build, kernel, dp in jobs:
            if args.skip_done and (build, kernel, dp, args.integrator) in done:
                continue
            row = run_accuracy(bins[build], build, kernel, dp, args.integrator, args.threads,
                               args.end_time, args.write_interval)
            append_row(row)
            print(" ".join(f"{k}={v}" for k, v in row.items()), flush=True)
    plot(read_rows())
    write_table(read_rows())


if __name__ == "__main__":
    main()
