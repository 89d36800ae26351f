#!/usr/bin/env python3
"""Speed ratios measured in one invocation, same machine, same input.

  scripts/bench/bench.py build   Debian's /usr/bin/liggghts vs the project's build (stock input)
  scripts/bench/bench.py model   stock hooke/stiffness+history+cdt vs hooke/cg (l = 1), project build
  scripts/bench/bench.py levels  stock hooke/stiffness+history+cdt vs hooke/cg with four factor levels
                                 present (1, 2, 4, 8 on the same spheres: mixed-factor table lookups)
  scripts/bench/bench.py hertz   stock hertz+history+cdt vs hertz/cg (l = 1)
  scripts/bench/bench.py hertzlevels  stock hertz+history+cdt vs hertz/cg with four factor levels present
  scripts/bench/bench.py mcg     hooke/cg vs hooke/cg + MCG growth + empty refinement/coarsening zones
  scripts/bench/bench.py growth  a settled bed refined from factor 2 toward 1 while timed: growth rule
                                 threshold vs relax, with the share of the run spent in growth
  options: --reps N (default 3, interleaved), --nsteps N, --lx L, --np N

Prints the 'Loop time' of the timed run of every repetition, the medians and their ratio, and the
ratio of the fastest repetitions (noise on a shared host only adds time).
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
try:
    from mcgtools import mpi_launcher
    from mcgtools.revision import machine
except ImportError:  # scripts/setup makes .venv know scripts/mcgtools
    sys.exit("bench.py: needs the project's Python helpers: run it with .venv/bin/python (scripts/setup makes it) "
             "or with PYTHONPATH=scripts")


def loop_time(binary, model, args, extra=()):
    wd = tempfile.mkdtemp(prefix="mcgbench-")
    for f in ("in.bench", "in.model.stock", "in.model.cg", "in.model.mcgempty", "in.model.growth", "in.model.hertz",
              "in.model.hertzcg"):
        os.symlink(os.path.join(HERE, f), os.path.join(wd, f))
    cmd = [binary, "-in", "in.bench", "-echo", "none", "-var", "model", model,
           "-var", "nsteps", str(args.nsteps), "-var", "lx", str(args.lx)] + list(extra)
    if args.np > 1:
        cmd = mpi_launcher(args.np) + cmd
    out = subprocess.run(cmd, cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT).stdout.decode(errors="replace")
    times = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", out)
    if len(times) < 2:
        sys.exit("benchmark run failed (%s %s):\n%s" % (binary, model, out[-3000:]))
    t, steps, atoms = times[-1]
    share = re.findall(r"in growth \(([0-9.]+)% of the run[):]", out)
    if share:
        print("  growth: %s%% of the timed run" % share[-1])
    if "unoptimized" in out.lower():
        print("  WARNING: %s reports an unoptimized contact-model path" % binary)
    return float(t), int(steps), int(atoms)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=["build", "model", "levels", "hertz", "hertzlevels", "mcg", "growth"])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--nsteps", type=int, default=4000)
    ap.add_argument("--lx", type=float, default=0.03)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--bin", default=os.environ.get("LIGGGHTS_BIN", os.path.join(ROOT, "build", "liggghts")))
    args = ap.parse_args()
    if args.what == "build":
        cases = [("debian /usr/bin/liggghts", "/usr/bin/liggghts", "stock"), ("project build", args.bin, "stock")]
    elif args.what == "model":
        cases = [("stock hooke/stiffness", args.bin, "stock"), ("hooke/cg l=1", args.bin, "cg")]
    elif args.what == "levels":
        cases = [("stock hooke/stiffness", args.bin, "stock"), ("hooke/cg 4 levels", args.bin, "cg", ("-var", "levels", "1"))]
    elif args.what == "hertz":
        cases = [("stock hertz", args.bin, "hertz"), ("hertz/cg l=1", args.bin, "hertzcg")]
    elif args.what == "hertzlevels":
        cases = [("stock hertz", args.bin, "hertz"), ("hertz/cg 4 levels", args.bin, "hertzcg", ("-var", "levels", "1"))]
    elif args.what == "mcg":
        cases = [("hooke/cg l=1", args.bin, "cg"), ("hooke/cg + idle MCG", args.bin, "mcgempty")]
    else:
        cases = [("growth rule threshold", args.bin, "growth", ("-var", "grule", "threshold")),
                 ("growth rule relax", args.bin, "growth", ("-var", "grule", "relax"))]
    print("machine: %s" % machine(), flush=True)
    res = {c[0]: [] for c in cases}
    for r in range(args.reps):
        for case in cases:
            label, binary, model = case[:3]
            t, steps, atoms = loop_time(binary, model, args, case[3] if len(case) > 3 else ())
            res[label].append(t)
            print("rep %d  %-26s %8.3f s  (%d steps, %d atoms, %.3g particle-steps/s)"
                  % (r + 1, label, t, steps, atoms, steps * atoms / t), flush=True)
    base, new = (statistics.median(res[c[0]]) for c in cases)
    print("median %-26s %8.3f s" % (cases[0][0], base))
    print("median %-26s %8.3f s" % (cases[1][0], new))
    print("RATIO %s / %s = %.3f" % (cases[1][0], cases[0][0], new / base))
    # noise on a shared host only adds time: the fastest repetitions bound the ratio too
    print("ratio of the fastest repetitions = %.3f (spread of the reference %.3f-%.3f s)"
          % (min(res[cases[1][0]]) / min(res[cases[0][0]]), min(res[cases[0][0]]), max(res[cases[0][0]])))


if __name__ == "__main__":
    main()
