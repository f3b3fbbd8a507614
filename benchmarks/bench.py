#!/usr/bin/python3
"""Speed benchmark harness: runs a named benchmark case several times and reports medians.

  benchmarks/bench.py damBreakDsph2D                      # this build, 1 and 2 threads
  benchmarks/bench.py damBreakDsph2D --dp 0.01,0.005 --integrator Verlet,Symplectic
  benchmarks/bench.py damBreakDsph2D --baseline-build build-base   # side by side, alternating
  benchmarks/compare [REF]                                # builds REF (default: main) and compares

For each (case, dp, integrator, threads) it runs tfsphSolver -maxSteps STEPS REPEATS times (a
fresh process each; the repeats of all configurations and builds interleaved, so that load
from other processes spreads over all of them) and reports the median particle-steps/s
(steps x N / the solver's time-loop wall time), ns per particle-step split by phase (the
solver's own timers, TFSPH_PHASE_TIMES: neighbour lists, wall loop, fluid loop, the soil's
pair loop and law, integration, output), peak RSS and memory per particle (RSS slope between the two smallest resolutions), and
the CPUs other processes kept busy during the run. Rows go to a CSV (--csv); --markdown
writes the summary table. benchmarks/baseline.csv holds the numbers of the commit that
introduced this harness: the summary quotes the ratio to it where the configuration matches.
"""

import argparse
import csv
import os
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import damBreak2D as db  # noqa: E402  (shared helpers: run_child, snapshot_build, regexes)

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
# Phases of the time loop (they add up to the loop's time); output (VTK writes) is timed per
# write, since the speed runs write only outside the timed loop (t = 0 and the last step).
# The water reports wallLoop and fluidLoop, the soil wallLoop (the walls' stress), soilLoop (its
# pair sums) and soilLaw (the stress rates); a phase a solver lacks is 0 (nan for a build that
# wrote no phase times).
PHASES = ("neighbours", "wallLoop", "fluidLoop", "soilLoop", "soilLaw", "integration")

# name -> (case directory relative to a source tree, default dp values [m])
CASES = {
    "damBreakDsph2D": ("benchmarks/damBreakDsph2D", "0.01"),
    "damBreak2D": ("tutorials/damBreak2D", "0.00142875"),
    "damBreak3D": ("tutorials/damBreak3D", None),
    "periodicBox3D": ("benchmarks/periodicBox3D", None),
    # dry soil (Bui et al. 2008 column collapse), its own Symplectic: --integrator Symplectic
    "granularCollapse2D": ("tutorials/granularCollapse2D", "0.002"),
}


def set_line(path, key, value):
    """Replace the top-level line 'key: ...' of a case dictionary."""
    db.set_key(path, key, value)


def make_case(dst, name, dp, integrator, end_time, kernel=None, root=ROOT):
    """A copy of the named case from the source tree `root` (a build reads the case layout of
    its own sources), with the spacing, integrator, kernel and end time set."""
    src = Path(root) / CASES[name][0]
    if dst.exists():
        db.shutil.rmtree(dst)
    db.shutil.copytree(src, dst, ignore=db.shutil.ignore_patterns("VTK", "log.*", "postProcessing"))
    if dp:
        set_line(dst / "constant" / "geometry", "particleSpacing", dp)
    if integrator:
        value = "{type: Verlet, eulerEvery: 40}" if integrator == "Verlet" else "{type: Symplectic}"
        set_line(dst / "system" / "sphSchemes", "timeIntegration", value)
    if kernel:
        set_line(dst / "system" / "sphSchemes", "kernel", f"{{type: {kernel}}}")
    set_line(dst / "system" / "controlDict", "endTime", str(end_time))
    set_line(dst / "system" / "controlDict", "writeInterval", str(end_time))
    return dst


def read_phases(path):
    """{phase: (seconds, calls)} from the solver's TFSPH_PHASE_TIMES file."""
    out = {}
    if path.exists():
        for row in csv.reader(path.open()):
            out[row[1]] = (float(row[2]), int(row[3]))
        path.unlink()
    return out


def run_once(bindir, case, threads, steps, wait_policy):
    phases_file = case / "phases.csv"
    if phases_file.exists():
        phases_file.unlink()
    env = db.child_env(bindir, OMP_NUM_THREADS=str(threads), TFSPH_PHASE_TIMES=str(phases_file))
    if wait_policy == "default":
        env.pop("OMP_WAIT_POLICY", None)
    else:
        env["OMP_WAIT_POLICY"] = wait_policy
    db.clean_outputs(case)
    cmd = [str(bindir / "tfsphSolver"), "-case", str(case), "-quiet"]
    if steps:
        cmd += ["-maxSteps", str(steps)]
    rc, ext_wall, ru, others, _ = db.run_child(cmd, env, case / "stdout.tfsphSolver")
    log = (case / "log.tfsphSolver").read_text() if (case / "log.tfsphSolver").exists() else ""
    m_tot, m_end = db.RE_TOTAL.search(log), db.RE_END.search(log)
    if rc != 0 or not m_tot or not m_end:
        sys.exit(f"tfsphSolver failed (rc {rc}) in {case}:\n{log[-2000:]}")
    n, nsteps, wall = int(m_tot.group(1)), int(m_end.group(2)), float(m_end.group(3))
    row = {"particles": n, "steps": nsteps, "wall_s": wall,
           "particle_steps_per_s": nsteps * n / wall, "cpu_s": ru.ru_utime + ru.ru_stime,
           "maxrss_kib": ru.ru_maxrss, "others_cpus": others}
    ph = read_phases(phases_file)
    for p in PHASES:
        row[f"ns_{p}"] = 1e9 * ph.get(p, (float("nan"), 1))[0] / (nsteps * n)
    out_s, writes = ph.get("output", (float("nan"), 1))
    row["ms_per_write"] = 1e3 * out_s / max(writes, 1)
    row["particle_steps_per_cpu_s"] = nsteps * n / row["cpu_s"]
    return row


def median(rows, key):
    return statistics.median(r[key] for r in rows)


def summarise(runs):
    groups = {}
    for r in runs:
        groups.setdefault((r["build"], r["case"], r["dp"], r["integrator"], r["threads"]), []).append(r)
    out = []
    for (build, case, dp, integ, th), rows in groups.items():
        s = {"build": build, "case": case, "dp": dp, "integrator": integ, "threads": th,
             "particles": rows[0]["particles"], "steps": rows[0]["steps"], "repeats": len(rows),
             "particle_steps_per_s": median(rows, "particle_steps_per_s"),
             "min": min(r["particle_steps_per_s"] for r in rows),
             "max": max(r["particle_steps_per_s"] for r in rows),
             "maxrss_mib": median(rows, "maxrss_kib") / 1024,
             "others_cpus": median(rows, "others_cpus")}
        s["ns_per_particle_step"] = 1e9 / s["particle_steps_per_s"]
        for p in PHASES:
            s[f"ns_{p}"] = median(rows, f"ns_{p}")
        s["ms_per_write"] = median(rows, "ms_per_write")
        s["particle_steps_per_cpu_s"] = median(rows, "particle_steps_per_cpu_s")
        out.append(s)
    # speed-up against 1 thread and memory per particle (RSS slope between resolutions)
    for s in out:
        one = [o for o in out if o["threads"] == 1 and all(o[k] == s[k] for k in ("build", "case", "dp", "integrator"))]
        s["speedup"] = s["particle_steps_per_s"] / one[0]["particle_steps_per_s"] if one else float("nan")
        same = sorted((o for o in out if all(o[k] == s[k] for k in ("build", "case", "integrator", "threads"))),
                      key=lambda o: o["particles"])
        s["bytes_per_particle"] = float("nan")
        if len(same) >= 2 and same[1]["particles"] > same[0]["particles"]:
            s["bytes_per_particle"] = ((same[1]["maxrss_mib"] - same[0]["maxrss_mib"]) * 2**20 /
                                       (same[1]["particles"] - same[0]["particles"]))
    return out


def baseline_ratio(summary, baseline_csv):
    if not baseline_csv.exists():
        return
    base = {}
    for r in csv.DictReader(baseline_csv.open()):
        base[(r["case"], r["dp"], r["integrator"], r["threads"])] = float(r["particle_steps_per_s"])
    for s in summary:
        b = base.get((s["case"], s["dp"], s["integrator"], str(s["threads"])))
        s["vs_baseline_csv"] = s["particle_steps_per_s"] / b if b else float("nan")


def table(summary):
    head = ["build", "case", "dp", "integ.", "thr", "N", "steps", "Mps/s (min-max)", "ns/ps",
            *[f"ns {p}" for p in PHASES], "ms/write", "Mps/CPU-s", "speed-up", "RSS MiB",
            "B/particle", "others CPUs", "vs baseline.csv"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---:|" * len(head)]
    for s in summary:
        cells = [s["build"], s["case"], s["dp"], s["integrator"], s["threads"], s["particles"], s["steps"],
                 f"{s['particle_steps_per_s'] / 1e6:.2f} ({s['min'] / 1e6:.2f}-{s['max'] / 1e6:.2f})",
                 f"{s['ns_per_particle_step']:.0f}", *[f"{s[f'ns_{p}']:.0f}" for p in PHASES],
                 f"{s['ms_per_write']:.1f}", f"{s['particle_steps_per_cpu_s'] / 1e6:.2f}",
                 f"{s['speedup']:.2f}", f"{s['maxrss_mib']:.0f}", f"{s['bytes_per_particle']:.0f}",
                 f"{s['others_cpus']:.2f}", f"{s.get('vs_baseline_csv', float('nan')):.2f}"]
        lines.append("| " + " | ".join(str(c) for c in cells) + " |")
    return "\n".join(lines)


def ratios(summary, new, old):
    lines = []
    for s in summary:
        if s["build"] != new:
            continue
        o = [b for b in summary if b["build"] == old and all(b[k] == s[k] for k in ("case", "dp", "integrator", "threads"))]
        if o:
            lines.append(f"  {s['case']} dp {s['dp']} {s['integrator']} {s['threads']} thread(s): "
                         f"{new}/{old} = {s['particle_steps_per_s'] / o[0]['particle_steps_per_s']:.3f} "
                         f"(per CPU-second: "
                         f"{s['particle_steps_per_cpu_s'] / o[0]['particle_steps_per_cpu_s']:.3f})")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("--dp", help="comma-separated particle spacings [m] (default: the case's)")
    ap.add_argument("--integrator", default="Verlet", help="comma-separated: Verlet, Symplectic")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--steps", type=int, default=400, help="-maxSteps of each run (0: to endTime)")
    ap.add_argument("--end-time", type=float, default=100.0,
                    help="endTime of the runs [s] (with --steps 0: full runs, as DualSPHysics's TimeMax)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--wait-policy", default="default", choices=["default", "active", "passive"],
                    help="OMP_WAIT_POLICY of the runs: default (unset: libgomp spins briefly, then "
                    "sleeps, as a user's run), active, passive (kinder to a loaded machine)")
    ap.add_argument("--wait-quiet", type=float, default=0,
                    help="before each run wait up to this many s for other processes to use < 0.3 CPUs")
    ap.add_argument("--build", default=str(ROOT / "build"), help="build directory to measure")
    ap.add_argument("--baseline-build", help="a second build directory, run alternately")
    ap.add_argument("--baseline-source", help="the source tree of --baseline-build, whose copy "
                    "of the case it runs (default: this tree; needed when the case layout differs)")
    ap.add_argument("--csv", help="write every run and the summary to CSV (path prefix)")
    ap.add_argument("--markdown", help="write the summary table to this file")
    args = ap.parse_args()

    # A directory per invocation: two benchmarks running at once must not share cases or binaries.
    runs_dir = HERE / "runs" / f"bench_{os.getpid()}"
    builds = {"new": Path(args.build)}
    if args.baseline_build:
        builds["baseline"] = Path(args.baseline_build)
    bins = {k: db.snapshot_build(v.resolve(), runs_dir / f"bin_{k}") and runs_dir / f"bin_{k}" for k, v in builds.items()}
    dps = (args.dp or CASES[args.case][1] or "").split(",")
    configs = [(dp, integ, int(th)) for dp in dps for integ in args.integrator.split(",")
               for th in args.threads.split(",")]
    sources = {"new": ROOT, "baseline": Path(args.baseline_source or ROOT)}
    cases = {}
    for dp, integ, _ in configs:
        for build in builds:
            if (build, dp, integ) not in cases:
                cases[(build, dp, integ)] = make_case(
                    runs_dir / f"{args.case}_dp{dp}_{integ}_{build}", args.case, dp or None, integ,
                    args.end_time, root=sources[build])
    runs = []
    for rep in range(args.repeats):
        for dp, integ, th in configs:
            for build, bindir in bins.items():
                if args.wait_quiet:
                    db.wait_for_quiet(args.wait_quiet, 0.3)
                r = run_once(bindir, cases[(build, dp, integ)], th, args.steps, args.wait_policy)
                r.update(build=build, case=args.case, dp=dp, integrator=integ, threads=th, repeat=rep)
                runs.append(r)
                print(f"  {build:8s} dp {dp} {integ:10s} {th} thr: {r['particle_steps_per_s'] / 1e6:6.2f} M "
                      f"particle-steps/s (N {r['particles']}, others {r['others_cpus']:.2f} CPUs)", flush=True)
    summary = summarise(runs)
    baseline_ratio(summary, HERE / "baseline.csv")
    print(table(summary))
    if args.baseline_build:
        print("ratios (medians):\n" + ratios(summary, "new", "baseline"))
    print(f"load average now: {os.getloadavg()}")
    if args.csv:
        for suffix, rows in (("_runs.csv", runs), ("_summary.csv", summary)):
            with open(args.csv + suffix, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
                w.writeheader()
                w.writerows(rows)
    if args.markdown:
        Path(args.markdown).write_text(table(summary) + "\n")


if __name__ == "__main__":
    main()
