#!/usr/bin/env python3
"""Cost of the two-fluid mixture per particle-step against the water-only loop.

    benchmarks/mixture.py [--solver build/applications/tfsphSolver] [--steps 300] [--repeats 3]
                          [--threads 2] [--baseline-solver OTHER/tfsphSolver]
                          [--out benchmarks/results/mixture]

Runs tutorials/saturatedColumn2D (water 2400 and soil 1200 particles coupled by
twoFluidMixture), the same on the paper's pairwise drag (dragSlip: pairwise, against the
default interpolated slip: the cost of the slips' passes) and the same tank with its soil
removed (water only: no soil phase, no interaction), each -maxSteps STEPS, interleaved, REPEATS
times (with --baseline-solver, the default mixture also with that solver, another build, in the
same interleaving), and reads the solver's own stage
timers (TFSPH_PHASE_TIMES). Per stage and in total it reports microseconds per particle-step
(stage seconds / (particles of the scene x steps)) and, for the mixture's stages, per particle
of the phase they run over (the mixture loop over water plus soil). Medians over the repeats,
with min-max. Writes <out>.csv, <out>.md and <out>.png.
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAGES = ("neighbours", "wallLoop", "fluidLoop", "soilLoop", "soilLaw", "mixtureLoop",
          "integration")


def prepare(work, name, water_only, drag_slip=None):
    d = os.path.join(work, name)
    shutil.rmtree(d, ignore_errors=True)
    for sub in ("system", "constant"):
        shutil.copytree(os.path.join(TOP, "tutorials", "saturatedColumn2D", sub),
                        os.path.join(d, sub))
    if water_only:
        props = os.path.join(d, "constant", "phaseProperties")
        text = open(props).read()
        text = text[:text.index("  soil:")]  # the water phase alone, no interaction
        open(props, "w").write(text)
        geometry = os.path.join(d, "constant", "geometry")
        lines = open(geometry).readlines()
        open(geometry, "w").write("".join(l for l in lines if "name: bed" not in l))
        schemes = os.path.join(d, "system", "sphSchemes")
        text = open(schemes).read()
        open(schemes, "w").write(text[:text.index("interactions:")])
    if drag_slip:
        schemes = os.path.join(d, "system", "sphSchemes")
        text = open(schemes).read()
        if "\n  mixture:\n" not in text:
            sys.exit(f"{schemes}: no 'mixture:' entry under 'interactions:'; update this script")
        open(schemes, "w").write(text.replace("\n  mixture:\n",
                                              f"\n  mixture:\n    dragSlip: {drag_slip}\n", 1))
    return d


def run(solver, d, steps, threads):
    """{stage: seconds}, particles, steps of one run."""
    shutil.rmtree(os.path.join(d, "VTK"), ignore_errors=True)
    times = os.path.join(d, "phaseTimes.csv")
    if os.path.exists(times):
        os.remove(times)
    env = dict(os.environ, TFSPH_PHASE_TIMES=times, OMP_NUM_THREADS=str(threads))
    subprocess.run([solver, "-case", d, "-maxSteps", str(steps)], check=True, env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    out, particles, n = {}, 0, 0
    for line in open(times):
        f = line.strip().split(",")
        out[f[1]] = float(f[2])
        particles, n = int(f[4]), int(f[5])
    return out, particles, n


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--solver", default=os.path.join(TOP, "build", "applications", "tfsphSolver"))
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--baseline-solver", help="another build's tfsphSolver, run on the mixture too")
    ap.add_argument("--out", default=os.path.join(TOP, "benchmarks", "results", "mixture"))
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="tfsphMixture")
    cases = {"mixture": prepare(work, "mixture", False),
             "mixture, pairwise drag": prepare(work, "pairwise", False, "pairwise"),
             "water only": prepare(work, "water", True)}
    solvers = {k: a.solver for k in cases}
    if a.baseline_solver:
        cases["mixture, baseline build"] = cases["mixture"]
        solvers["mixture, baseline build"] = a.baseline_solver
    samples = {k: [] for k in cases}
    for _ in range(a.repeats):
        for k, d in cases.items():
            samples[k].append(run(solvers[k], d, a.steps, a.threads))
    rows = []
    for k, runs in samples.items():
        particles, steps = runs[0][1], runs[0][2]
        for stage in STAGES + ("total",):
            us = [1e6 * (sum(r[0].get(s, 0.0) for s in STAGES) if stage == "total"
                         else r[0].get(stage, 0.0)) / (particles * steps) for r in runs]
            rows.append((k, stage, particles, steps, statistics.median(us), min(us), max(us)))
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out + ".csv", "w") as f:
        f.write("scene,stage,particles,steps,us_per_particle_step_median,min,max\n")
        for r in rows:
            f.write(f"{r[0]},{r[1]},{r[2]},{r[3]},{r[4]:.5g},{r[5]:.5g},{r[6]:.5g}\n")
    get = {(r[0], r[1]): r for r in rows}
    mix, water = get[("mixture", "total")], get[("water only", "total")]
    pair = get[("mixture, pairwise drag", "total")]
    with open(a.out + ".md", "w") as f:
        f.write(f"Mixture against water only (tutorials/saturatedColumn2D), {a.steps} steps, "
                f"{a.threads} threads, medians of {a.repeats} (min-max), us per particle-step:\n\n")
        f.write("| stage | " + " | ".join(cases) + " |\n|---|" + "---|" * len(cases) + "\n")
        for stage in STAGES + ("total",):
            cells = [get[(k, stage)] for k in cases]
            f.write(f"| {stage} | " + " | ".join(f"{c[4]:.3f} ({c[5]:.3f}-{c[6]:.3f})" for c in cells)
                    + " |\n")
        f.write(f"\nScenes: mixture {mix[2]} particles (water, soil, walls), water only "
                f"{water[2]}. The mixture loop costs "
                f"{get[('mixture', 'mixtureLoop')][4]:.3f} us per particle-step of the scene; "
                f"per step the mixture scene costs {mix[4] * mix[2] / (water[4] * water[2]):.2f} "
                f"times the water-only one; the interpolated slip costs {mix[4] / pair[4]:.3f} times "
                f"the pairwise drag per particle-step (mixture loop "
                f"{get[('mixture', 'mixtureLoop')][4] / get[('mixture, pairwise drag', 'mixtureLoop')][4]:.2f}"
                f" times).\n")
        if a.baseline_solver:
            base = get[("mixture, baseline build", "total")]
            f.write(f"\nThis build against the baseline build ({a.baseline_solver}), the same case: "
                    f"{mix[4] / base[4]:.3f} per particle-step.\n")
    fig, ax = plt.subplots(figsize=(7.5, 4))
    width = 0.8 / len(cases)
    xs = range(len(STAGES))
    for j, k in enumerate(cases):
        ax.bar([x + (j - (len(cases) - 1) / 2) * width for x in xs], [get[(k, s)][4] for s in STAGES], width,
               yerr=[[get[(k, s)][4] - get[(k, s)][5] for s in STAGES],
                     [get[(k, s)][6] - get[(k, s)][4] for s in STAGES]], label=k, capsize=2)
    ax.set_xticks(list(xs))
    ax.set_xticklabels(STAGES, rotation=25, fontsize=8)
    ax.set_ylabel("us per particle-step")
    ax.set_title(f"saturatedColumn2D: mixture against water only ({a.threads} threads, "
                 f"median of {a.repeats})", fontsize=9)
    ax.legend()
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(a.out + ".png", dpi=130)
    print(open(a.out + ".md").read())
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
