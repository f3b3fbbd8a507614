#!/usr/bin/env python3
"""Cost of controlDict's vtkFormat per VTK write: size and time of `binary` (inline base64 +
zlib, the default, read by every ParaView) against `appended` (raw appended + zlib).

    benchmarks/vtkFormat.py [--solver build/applications/tfsphSolver] [--cases damBreak2D ...]
                            [--steps 100] [--repeats 3] [--out benchmarks/results/vtkFormat.md]

For each water tutorial (at its own size) it runs tfsphSolver -maxSteps STEPS in each format,
interleaved, REPEATS times, writing at every step (writeInterval far below the time step: the
step is shortened to hit each write time, at the same cost per step). Time per write = the
solver's own `output` phase time (TFSPH_PHASE_TIMES: every block's .vtp, the .pvd, temporary
name and rename) / its number of writes, median over the repeats (with min-max); size per
write = the bytes of one write time's .vtp files (every block).
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def set_key(path, key, value):
    text = open(path).read()
    text, n = re.subn(rf"^{key}:.*$", f"{key}: {value}", text, flags=re.M)
    if n == 0:
        text += f"\n{key}: {value}\n"
    open(path, "w").write(text)


def prepare(case, work, mode):
    d = os.path.join(work, f"{case}_{mode}")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for sub in ("system", "constant"):
        shutil.copytree(os.path.join(TOP, "tutorials", case, sub), os.path.join(d, sub))
    cd = os.path.join(d, "system", "controlDict")
    set_key(cd, "writeInterval", "1e-12")
    set_key(cd, "vtkFormat", mode)
    return d


def run(solver, d, steps):
    """Seconds per write of the solver's output phase."""
    shutil.rmtree(os.path.join(d, "VTK"), ignore_errors=True)
    times = os.path.join(d, "phaseTimes.csv")
    if os.path.exists(times):
        os.remove(times)
    env = dict(os.environ, TFSPH_PHASE_TIMES=times)
    subprocess.run([solver, "-case", d, "-maxSteps", str(steps)], check=True, env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for line in open(times):
        f = line.strip().split(",")
        if f[1] == "output":
            return float(f[2]) / int(f[3])
    sys.exit(f"vtkFormat.py: no output phase in {times}")


def write_size(d):
    """Bytes and file count of the last write index's .vtp files."""
    files = []
    for root, _, names in os.walk(os.path.join(d, "VTK")):
        files += [os.path.join(root, n) for n in names if n.endswith(".vtp")]
    last = max(re.search(r"_(\d+)\.vtp$", f).group(1) for f in files)
    sel = [f for f in files if f.endswith(f"_{last}.vtp")]
    return sum(os.path.getsize(f) for f in sel), len(files), len(sel)


def particles(d):
    log = open(os.path.join(d, "log.tfsphSolver")).read()
    m = re.search(r"total (\d+) particles", log)
    return int(m.group(1)) if m else -1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--solver", default=shutil.which("tfsphSolver")
                    or os.path.join(TOP, "build/applications/tfsphSolver"))
    ap.add_argument("--cases", nargs="+", default=["damBreak2D", "damBreak3D"])
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=os.path.join(TOP, "benchmarks/results/vtkFormat.md"))
    args = ap.parse_args()
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    work = tempfile.mkdtemp(prefix="tfsphVtkFormat")
    rows = []
    try:
        for case in args.cases:
            dirs = {m: prepare(case, work, m) for m in ("binary", "appended")}
            per = {m: [] for m in dirs}
            for _ in range(args.repeats):
                for m, d in dirs.items():
                    per[m].append(run(args.solver, d, args.steps))
            res = {}
            for m, p in per.items():
                size, nfiles, blocks = write_size(dirs[m])
                res[m] = (size, statistics.median(p), min(p), max(p), nfiles // blocks)
            rows.append((case, particles(dirs["binary"]), res))
            b, a = res["binary"], res["appended"]
            print(f"{case}: binary {b[0] / 1e3:.1f} kB, {1e3 * b[1]:.2f} ms per write; appended "
                  f"{a[0] / 1e3:.1f} kB, {1e3 * a[1]:.2f} ms per write", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)

    out = ["# vtkFormat: size and time per VTK write", "",
           f"`benchmarks/vtkFormat.py --steps {args.steps} --repeats {args.repeats}`, "
           f"OMP_NUM_THREADS={os.environ['OMP_NUM_THREADS']}, on {os.uname().nodename} "
           f"({os.cpu_count()} cores; shared: wall times are noisy). A write = every block's .vtp "
           "of one write time (zlib in both modes). Time per write = the solver's `output` phase "
           "time (every block's .vtp and the .pvd) / writes, median over the repeats.", "",
           "| Case | Particles (all sets) | Format | Size per write | Time per write, median (min-max) |",
           "|---|---|---|---|---|"]
    for case, n, res in rows:
        for m in ("binary", "appended"):
            s, med, lo, hi, _ = res[m]
            out.append(f"| {case} | {n} | `{m}` | {s / 1e3:.1f} kB | {1e3 * med:.2f} ms "
                       f"({1e3 * lo:.2f}-{1e3 * hi:.2f}) |")
        b, a = res["binary"], res["appended"]
        out.append(f"| {case} | | binary / appended | {b[0] / a[0]:.3f} | {b[1] / a[1]:.2f} |")
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        f.write("\n".join(out) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
