#!/usr/bin/python3
"""Granular collapse 2D benchmark: soil-solver speed and runout accuracy versus cost.

Copies tutorials/granularCollapse2D (Bui et al. 2008, aluminium bars, L0 = 0.2 m, H0 = 0.1 m) into
scratch cases under benchmarks/runs/, changes only constant/geometry particleSpacing and
system/controlDict endTime/writeInterval, and runs:

  speed     tfsphSolver to endTime SPEED_TIME (0.05 s, the column starting to collapse;
            writeInterval = endTime) at dx = 0.005 and 0.0025 m with 1 and 2 threads
            (OMP_WAIT_POLICY=passive), REPEATS interleaved repeats, medians of particle-steps/s
            (steps x particles / solver wall time of the time loop), ns per particle-step,
            speed-up, peak RSS (os.wait4 rusage).
  accuracy  runs to the deposit (endTime 0.6 s: the toe moves < 1 mm after it) at dx = 0.01,
            0.005, 0.0025 m, 2 threads passive; the final toe (largest x of the soil + dx/2, from
            tfsphToCsv) and the runout error |toe - 0.35 m| / 0.35 m, 0.35 m being the centre of
            the acceptance band [0.30, 0.40] m of tests/data/granularCollapse_Bui2008.md
            (not a measured value: the experiment's band comes from runout laws with lambda 1.2-1.8).

Outputs (default): benchmarks/results/granularCollapse2D_{speed,speed_runs,accuracy,toes}.csv,
benchmarks/results/granularCollapse2D.md, benchmarks/results/granularCollapse2D_run_info.json,
docs/figures/granularCollapse2D_{speed,runout_vs_time,toe}.png.
--quick (dx 0.01 and 0.005, 1 repeat, accuracy at 0.01 only) writes to benchmarks/runs/quick/.

Uses the harness functions of benchmarks/damBreak2D.py (child runs, load measurement, CSV, tables).
Speed numbers are noisy on a shared machine (medians, with min/max); no test asserts them.
"""

import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import damBreak2D as h  # noqa: E402  (harness: run_child, solver_run, write_csv, ...)

ROOT = HERE.parent
TUTORIAL = ROOT / "tutorials" / "granularCollapse2D"
TOE_BAND = (0.30, 0.40)          # [m] acceptance band of the final toe
TOE_REF = sum(TOE_BAND) / 2      # [m] its centre, the reference of the runout error
L0, H0 = 0.2, 0.1                # [m] column of the tutorial (checked against its geometry)
SPEED_TIME = 0.05                # [s]


def make_case(dst, dx, end_time, write_interval):
    if dst.exists():
        shutil.rmtree(dst)
    dst.mkdir(parents=True)
    for sub in ("system", "constant"):
        shutil.copytree(TUTORIAL / sub, dst / sub)
    text = (dst / "constant" / "geometry").read_text()
    if f"max: [{L0:g}, {H0:g}]" not in text:
        sys.exit(f"{TUTORIAL}/constant/geometry: the column is no longer {L0:g} x {H0:g} m; update this script")
    h.set_key(dst / "constant" / "geometry", "particleSpacing", f"{dx:g}")
    h.set_key(dst / "system" / "controlDict", "endTime", f"{end_time:g}")
    h.set_key(dst / "system" / "controlDict", "writeInterval", f"{write_interval:g}")
    return dst


def snapshot_build(build, dst):
    """Private copy of tfsphSolver, tfsphToCsv and libtfsph (build/ may be rebuilt meanwhile)."""
    for attempt in range(10):
        if dst.exists():
            shutil.rmtree(dst)
        dst.mkdir(parents=True)
        try:
            for exe in ("tfsphSolver", "tfsphToCsv"):
                shutil.copy2(build / "applications" / exe, dst / exe)
            for lib in (build / "src").glob("libtfsph.so*"):
                shutil.copy2(lib.resolve(), dst / lib.name)
            r = subprocess.run([str(dst / "tfsphSolver"), "-listModels", "soilLaw"], env=h.child_env(dst),
                               capture_output=True, text=True)
            if r.returncode == 0 and "DruckerPragerNonAssociated" in r.stdout:
                mtime = max(p.stat().st_mtime for p in dst.iterdir())
                return time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(mtime))
        except OSError:
            pass
        print("  build/ is being rebuilt; retrying the snapshot in 15 s", flush=True)
        time.sleep(15)
    sys.exit(f"could not take a working snapshot of {build}")


def deposit(bindir, case, dx):
    """Final toe, height at the wall and max |v| from the last write time (tfsphToCsv)."""
    out = case / "postProcessing" / "soil_last.csv"
    out.parent.mkdir(exist_ok=True)
    r = subprocess.run([str(bindir / "tfsphToCsv"), "-case", str(case), "--block", "soil", "--output", str(out)],
                       env=h.child_env(bindir), capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"tfsphToCsv failed in {case}:\n{r.stdout[-1000:]}{r.stderr[-1000:]}")
    with open(out) as f:
        rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    toe = max(p["x"] for p in rows) + 0.5 * dx
    wall = [p["y"] for p in rows if p["x"] < dx]
    vmax = max((p["velocity_0"] ** 2 + p["velocity_1"] ** 2) ** 0.5 for p in rows)
    return {"toe": toe, "height_at_wall": max(wall) + 0.5 * dx if wall else 0.0, "vmax_end": vmax,
            "runout_error": abs(toe - TOE_REF) / TOE_REF, "in_band": int(TOE_BAND[0] <= toe <= TOE_BAND[1])}, rows


def speed_phase(args, runs_dir):
    cases = {dx: make_case(runs_dir / f"speed_dx{dx:g}", dx, SPEED_TIME, SPEED_TIME) for dx in args.speed_dx}
    rows, k, total = [], 0, args.repeats * len(cases) * len(args.configs)
    for rep in range(args.repeats):  # interleaved, so that bursts of load spread over the configs
        for dx, case in cases.items():
            for cfg in args.configs:
                k += 1
                res = h.solver_run(args.bindir, case, cfg, None, args.speed_timeout)
                res.update({"dx": dx, "repeat": rep, "load1_after": os.getloadavg()[0]})
                rows.append(res)
                print(f"  speed {k}/{total}: dx {dx:g}  N {res['particles']:5d}  {h.config_label(cfg):34s} "
                      f"{res['steps']} steps {res['solver_wall_s']:7.2f} s  {res['particle_steps_per_s']:.3g} "
                      f"particle-steps/s  others {res['others_cpus_during']:.2f} CPUs  load1 {res['load1_before']:.1f}",
                      flush=True)
    return rows


def summarize_speed(rows, configs):
    summary = []
    for dx in sorted({r["dx"] for r in rows}, reverse=True):
        for cfg in configs:
            sel = [r for r in rows if r["dx"] == dx and str(r["config"]) == cfg]
            if not sel:
                continue
            pss = [r["particle_steps_per_s"] for r in sel]
            med = statistics.median(pss)
            summary.append({
                "dx": dx, "particles": sel[0]["particles"], "soil_particles": sel[0]["fluid_particles"],
                "config": cfg, "threads": sel[0]["threads"], "steps": sel[0]["steps"], "repeats": len(sel),
                "median_wall_s": statistics.median(r["solver_wall_s"] for r in sel),
                "median_particle_steps_per_s": med, "min_particle_steps_per_s": min(pss),
                "max_particle_steps_per_s": max(pss), "ns_per_particle_step": 1e9 / med,
                "ns_per_soil_particle_step": 1e9 / med * sel[0]["particles"] / sel[0]["fluid_particles"],
                "median_cpus_used": statistics.median(r["cpu_s"] / r["external_wall_s"] for r in sel),
                "median_maxrss_mib": statistics.median(r["maxrss_kib"] for r in sel) / 1024.0,
                "median_others_cpus": statistics.median(r["others_cpus_during"] for r in sel),
                "median_load1": statistics.median(r["load1_before"] for r in sel),
            })
    base = {s["dx"]: s["median_particle_steps_per_s"] for s in summary if s["threads"] == 1}
    for s in summary:
        s["speedup_vs_1"] = s["median_particle_steps_per_s"] / base[s["dx"]] if s["dx"] in base else float("nan")
    return summary


def accuracy_phase(args, runs_dir):
    rows, toes = [], []
    for dx in args.accuracy_dx:
        case = make_case(runs_dir / f"acc_dx{dx:g}", dx, args.end_time, args.write_interval)
        res = h.solver_run(args.bindir, case, args.accuracy_config)
        dep, _ = deposit(args.bindir, case, dx)
        res.update({"dx": dx, "L0_dx": round(L0 / dx), **dep, "load1_after": os.getloadavg()[0]})
        rows.append(res)
        # the toe at every write time, for the deposit figure and to show the deposit is at rest
        for t in h_write_times(case):
            out = case / "postProcessing" / "soil_t.csv"
            subprocess.run([str(args.bindir / "tfsphToCsv"), "-case", str(case), "--block", "soil",
                            "--time", repr(t), "--output", str(out)], env=h.child_env(args.bindir),
                           check=True, capture_output=True)
            with open(out) as f:
                xs = [float(r["x"]) for r in csv.DictReader(f)]
            toes.append({"dx": dx, "t": t, "toe": max(xs) + 0.5 * dx})
        print(f"  accuracy: dx {dx:g}  N {res['particles']:5d}  {res['steps']} steps  {res['solver_wall_s']:7.1f} s  "
              f"toe {dep['toe']:.4f} m  error {100 * dep['runout_error']:.1f} %  height at wall "
              f"{dep['height_at_wall']:.4f} m  max|v| {dep['vmax_end']:.2g} m/s  others "
              f"{res['others_cpus_during']:.2f} CPUs", flush=True)
    return rows, toes


def h_write_times(case):
    import xml.etree.ElementTree as ET
    root = ET.parse(case / "VTK" / f"{case.name}.pvd").getroot()
    return sorted({float(d.get("timestep")) for d in root.iter("DataSet") if d.get("name") == "soil"})


def describe_case(runs_dir):
    """The physics of the cases that were run, from their own dictionaries (the tutorial may change)."""
    texts = {}
    for case in sorted(runs_dir.glob("*_dx*")):
        lines = []
        for f in ("system/sphSchemes", "constant/phaseProperties"):
            if (case / f).exists():
                lines += [ln.split("#")[0].strip() for ln in (case / f).read_text().splitlines()]
        texts[case.name] = "; ".join(ln for ln in lines if ln and not ln.endswith(":") and not ln.startswith("application"))
    if not texts:
        return "no case directories found"
    distinct = sorted(set(texts.values()))
    if len(distinct) == 1:
        return "`" + distinct[0] + "`"
    return "the dictionaries DIFFER between runs: " + " | ".join(f"{k}: `{v}`" for k, v in texts.items())


def plot_speed(summary, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for cfg, mk in zip(dict.fromkeys(s["config"] for s in summary), "os^"):
        sel = sorted((s for s in summary if s["config"] == cfg), key=lambda s: s["particles"])
        med = [s["median_particle_steps_per_s"] for s in sel]
        ax.errorbar([s["particles"] for s in sel], med,
                    yerr=[[m - s["min_particle_steps_per_s"] for m, s in zip(med, sel)],
                          [s["max_particle_steps_per_s"] - m for m, s in zip(med, sel)]],
                    marker=mk, capsize=3, label=h.config_label(cfg))
        for s in sel:
            ax.annotate(f"dx={s['dx']:g}", (s["particles"], s["median_particle_steps_per_s"]),
                        textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xscale("log")
    ax.set_xlabel("particles N (soil + walls)")
    ax.set_ylabel("particle-steps / s (median, bars min-max)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    others = statistics.median(s["median_others_cpus"] for s in summary)
    load = statistics.median(s["median_load1"] for s in summary)
    ax.set_title(f"granularCollapse2D soil solver, to t = {SPEED_TIME:g} s; others kept {others:.1f} CPUs busy, "
                 f"load1 {load:.1f}", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_accuracy(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    sel = sorted(rows, key=lambda r: -r["dx"])
    ax.plot([r["solver_wall_s"] for r in sel], [100 * r["runout_error"] for r in sel], "-o", color="C3")
    for r in sel:
        ax.annotate(f"dx={r['dx']:g}: toe {r['toe']:.3f} m", (r["solver_wall_s"], 100 * r["runout_error"]),
                    textcoords="offset points", xytext=(4, -10), fontsize=7)
    half = 100 * (TOE_BAND[1] - TOE_REF) / TOE_REF
    ax.axhspan(0, half, color="C2", alpha=0.15, label=f"toe inside the band [{TOE_BAND[0]:.2f}, {TOE_BAND[1]:.2f}] m")
    ax.set_xscale("log")
    ax.set_ylim(0, max(35, 1.2 * max(100 * r["runout_error"] for r in sel)))
    ax.set_xlabel(f"wall time to t = {sel[0]['t_end']:g} s [s], {h.config_label(sel[0]['config'])}")
    ax.set_ylabel(f"|toe - {TOE_REF:g} m| / {TOE_REF:g} m [%]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("granularCollapse2D runout error (vs the band centre) against cost", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_toes(toes, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for dx in sorted({t["dx"] for t in toes}, reverse=True):
        sel = [t for t in toes if t["dx"] == dx]
        ax.plot([t["t"] for t in sel], [t["toe"] for t in sel], "-", label=f"dx = {dx:g} m")
    ax.axhspan(*TOE_BAND, color="C2", alpha=0.15, label="acceptance band")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("toe = max x + dx/2 [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("granularCollapse2D toe against time", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_markdown(path, info, summary, acc, settings):
    lines = ["# granularCollapse2D benchmark results", "",
             f"Generated by `benchmarks/granularCollapse2D.py` on {info['date']}; machine: {info['cpu']}, "
             f"{info['cpus']} logical CPUs, Linux {info['kernel']}; commit {info['commit']}"
             f"{', build of ' + info['build'] if info.get('build') else ''}; uptime at the start: {info.get('uptime', '?')}.",
             "", settings, ""]
    if summary:
        lines += [f"## Speed (to t = {SPEED_TIME:g} s, median of repeats)", "",
                  h.fmt_table(["dx [m]", "N (soil)", "config", "steps", "wall [s]", "particle-steps/s (min-max)",
                               "ns/particle-step", "ns/soil-particle-step", "speed-up vs 1", "peak RSS [MiB]",
                               "CPUs used", "others [CPUs]", "load1"],
                              [[f"{s['dx']:g}", f"{s['particles']} ({s['soil_particles']})", h.config_label(s["config"]),
                                s["steps"], f"{s['median_wall_s']:.2f}",
                                f"{s['median_particle_steps_per_s']:.3g} ({s['min_particle_steps_per_s']:.3g}-"
                                f"{s['max_particle_steps_per_s']:.3g})", f"{s['ns_per_particle_step']:.0f}",
                                f"{s['ns_per_soil_particle_step']:.0f}", f"{s['speedup_vs_1']:.2f}",
                                f"{s['median_maxrss_mib']:.1f}", f"{s['median_cpus_used']:.2f}",
                                f"{s['median_others_cpus']:.2f}", f"{s['median_load1']:.1f}"] for s in summary]), ""]
    if acc:
        lines += [f"## Runout vs cost (to t = {acc[0]['t_end']:g} s, {h.config_label(acc[0]['config'])})", "",
                  f"Runout error = |toe - {TOE_REF:g} m| / {TOE_REF:g} m, {TOE_REF:g} m = the centre of the "
                  f"acceptance band [{TOE_BAND[0]:.2f}, {TOE_BAND[1]:.2f}] m (inside the band: error <= "
                  f"{100 * (TOE_BAND[1] - TOE_REF) / TOE_REF:.1f} %).", "",
                  h.fmt_table(["dx [m]", "L0/dx", "N", "steps", "solver wall [s]", "particle-steps/s", "toe [m]",
                               "runout error [%]", "in band", "height at wall [m]", "max speed at end [m/s]",
                               "others [CPUs]", "load1"],
                              [[f"{r['dx']:g}", r["L0_dx"], r["particles"], r["steps"], f"{r['solver_wall_s']:.1f}",
                                f"{r['particle_steps_per_s']:.3g}", f"{r['toe']:.4f}", f"{100 * r['runout_error']:.1f}",
                                "yes" if r["in_band"] else "no", f"{r['height_at_wall']:.4f}", f"{r['vmax_end']:.2g}",
                                f"{r['others_cpus_during']:.2f}", f"{r['load1_before']:.1f}"] for r in acc]), ""]
    path.write_text("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="smoke run (dx 0.01, 0.005; 1 repeat) to benchmarks/runs/quick/")
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--speed-dx", default="0.005,0.0025", help="dx of the speed runs [m]")
    ap.add_argument("--accuracy-dx", default="0.01,0.005,0.0025", help="dx of the accuracy runs [m]")
    ap.add_argument("--threads", default="1p,2p", help="speed configurations (as damBreak2D.py; p = passive)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--speed-timeout", type=float, default=300.0)
    ap.add_argument("--accuracy-config", default="2p")
    ap.add_argument("--end-time", type=float, default=0.6, help="endTime of the accuracy runs [s]")
    ap.add_argument("--write-interval", type=float, default=0.02, help="writeInterval of the accuracy runs [s]")
    ap.add_argument("--skip-speed", action="store_true", help="reuse the speed CSV of --results")
    ap.add_argument("--skip-accuracy", action="store_true", help="reuse the accuracy CSVs of --results")
    ap.add_argument("--results")
    ap.add_argument("--figures")
    args = ap.parse_args()
    if args.quick:
        args.speed_dx, args.accuracy_dx, args.repeats = "0.01,0.005", "0.01", 1
    args.speed_dx = [float(x) for x in args.speed_dx.split(",")]
    args.accuracy_dx = [float(x) for x in args.accuracy_dx.split(",")]
    args.configs = args.threads.split(",")
    runs_dir = HERE / "runs" / ("gc_quick" if args.quick else "gc_full")
    results = Path(args.results) if args.results else (runs_dir / "results" if args.quick else HERE / "results")
    figures = Path(args.figures) if args.figures else (runs_dir / "results" if args.quick else ROOT / "docs" / "figures")
    results.mkdir(parents=True, exist_ok=True)
    figures.mkdir(parents=True, exist_ok=True)

    info = h.machine_info()
    info["uptime"] = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    args.bindir = runs_dir / "bin"
    info_file = results / "granularCollapse2D_run_info.json"
    if not (args.skip_speed and args.skip_accuracy):
        info["build"] = snapshot_build(Path(args.build), args.bindir)
        info_file.write_text(json.dumps(info, indent=1) + "\n")
    elif info_file.exists():
        info = json.loads(info_file.read_text())
    print(f"granularCollapse2D benchmark: {info['cpu']}, {info['cpus']} CPUs, commit {info['commit']}, "
          f"{info['date']}; {info['uptime']}", flush=True)
    t0 = time.time()

    runs_csv, speed_csv = results / "granularCollapse2D_speed_runs.csv", results / "granularCollapse2D_speed.csv"
    if args.skip_speed:
        speed_runs = h.read_csv(runs_csv) if runs_csv.exists() else []
        args.configs = list(dict.fromkeys(str(r["config"]) for r in speed_runs))
    else:
        speed_runs = speed_phase(args, runs_dir)
        h.write_csv(runs_csv, speed_runs)
    summary = summarize_speed(speed_runs, args.configs)
    h.write_csv(speed_csv, summary)

    acc_csv, toes_csv = results / "granularCollapse2D_accuracy.csv", results / "granularCollapse2D_toes.csv"
    if args.skip_accuracy:
        acc = h.read_csv(acc_csv) if acc_csv.exists() else []
        toes = h.read_csv(toes_csv) if toes_csv.exists() else []
    else:
        acc, toes = accuracy_phase(args, runs_dir)
        h.write_csv(acc_csv, acc)
        h.write_csv(toes_csv, toes)

    settings = (f"Case: `tutorials/granularCollapse2D` as it was when the runs were made ({describe_case(runs_dir)}); "
                f"only `particleSpacing`, `endTime` and `writeInterval` changed. "
                f"Speed runs: endTime = writeInterval = {SPEED_TIME:g} s, configurations "
                f"{'; '.join(h.config_label(c) for c in args.configs)}, "
                f"{max(r['repeat'] for r in speed_runs) + 1 if speed_runs else 0} interleaved repeats. "
                f"Wall = the solver's own End-line time of the time loop. `others` = CPUs kept busy by other "
                f"processes during the run (/proc/stat); `load1` = 1-min load average before the run. "
                f"Shared 2-core machine: timings are noisy.")
    write_markdown(results / "granularCollapse2D.md", info, summary, acc, settings)
    try:
        if summary:
            plot_speed(summary, figures / "granularCollapse2D_speed.png")
        if acc:
            plot_accuracy(acc, figures / "granularCollapse2D_runout_vs_time.png")
            plot_toes(toes, figures / "granularCollapse2D_toe.png")
    except ImportError as e:
        print(f"no figures ({e}); run with /usr/bin/python3 (Debian matplotlib)")
    print((results / "granularCollapse2D.md").read_text())
    print(f"done in {time.time() - t0:.0f} s; results in {results}, figures in {figures}")


if __name__ == "__main__":
    main()
