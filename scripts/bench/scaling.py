#!/usr/bin/env python3
"""Parallel efficiency of the examples: each case at -np 1 and -np 2 in one invocation.

  scripts/bench/scaling.py [--cases rect,rect_z200,rect_zstack,conical,wurster] [--tend T] [--reps N]

Cases (all MCG, small size unless said, a shortened discharge so that a run takes minutes):
  rect         rectangular hopper MCG 4/2/1, the example's processor grid (* 1 1)
  rect_z200    the same with the refinement zones' passes every 200 steps instead of 50 (each
               pass that refines something forces a neighbour build: fewer builds)
  rect_zstack  the same with ranks stacked in z (LIGGGHTS' own choice for this box), without
               and with fix mcg/balance (the balancer must recover what the grid loses)
  conical      conical hopper MCG 8/4/2 (* * 1)
  wurster      Wurster coater `tiny`, MCG 4/2/1, DEM-CFD (mcgDEMFoam; needs the CFD build)

Prints, per case, the wall time of the whole run (set-up, filling, settling and discharge,
as a user waits for it) at 1 and 2 ranks, the speed-up and the efficiency speed-up / 2; for
the LIGGGHTS cases also the loop time of the discharge alone, for the Wurster case the solver's
time loop (DEM + CFD + coupling) and its shares. Repetitions are interleaved
(1, 2, 1, 2, ...) and the medians compared. The machine is named in the first line.

--ceiling also runs two copies of the 1-rank run at the same time (nothing shared between
them): their wall time against the lone run's is what the machine itself gives two processes
(shared memory bandwidth and caches, the host's scheduling), and 2 x lone / together the
speed-up no code could beat here. The last column is the efficiency against that ceiling.
"""
import argparse
import concurrent.futures
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
from bench import machine, mpi_launcher  # beside this file


def mpirun(np_):
    return mpi_launcher(np_)


def liggghts_case(example, extra):
    def run(np_, tend):
        binary = os.environ.get("LIGGGHTS_BIN", os.path.join(ROOT, "build", "liggghts"))
        ex = os.path.join(ROOT, "examples", example)
        inp = [f for f in os.listdir(ex) if f.startswith("in.")][0]
        wd = tempfile.mkdtemp(prefix="mcgscale-")  # the output; the run starts in the example's folder
        out = os.path.join(wd, "out")
        os.makedirs(out)
        cmd = mpirun(np_) + [binary, "-in", inp, "-echo", "none", "-log", os.path.join(out, "log.liggghts"),
                             "-var", "size", "small", "-var", "out", out, "-var", "tend", str(tend)] + extra
        t0 = time.time()
        p = subprocess.run(cmd, cwd=ex, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        wall = time.time() - t0
        log = p.stdout.decode(errors="replace")
        loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", log)
        if p.returncode != 0 or not loops:
            sys.exit("scaling: %s failed at -np %d:\n%s" % (example, np_, log[-3000:]))
        bal = re.findall(r"fix mcg/balance \S+ step \d+: imbalance ([0-9.]+) -> ([0-9.]+)", log)
        shutil.rmtree(wd, ignore_errors=True)
        return wall, float(loops[-1][0]), len(bal), None
    return run


def wurster_case():
    def run(np_, tend):
        wd = tempfile.mkdtemp(prefix="mcgscale-w-")
        cmd = [sys.executable, os.path.join(ROOT, "scripts", "run_wurster.py"), "--size", "tiny", "--mode", "mcg",
               "--l", "4", "--lmid", "2", "--lmin", "1", "--tsettle", "0.1", "--tend", str(tend), "--tw0", "0",
               "--tw1", str(tend), "--np", str(np_), "--out", os.path.join(wd, "case")]
        t0 = time.time()
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        wall = time.time() - t0
        if p.returncode != 0:
            sys.exit("scaling: wurster failed at -np %d:\n%s" % (np_, p.stdout.decode(errors="replace")[-3000:]))
        # the solver's own account of its time loop: DEM, CFD and coupling seconds
        loop, shares = float("nan"), None
        try:
            log = open(os.path.join(wd, "case", "log.mcgDEMFoam"), errors="replace").read()
            m = re.findall(r"mcg coupling \(run\): time shares DEM ([0-9.eE+-]+)%, CFD ([0-9.eE+-]+)%, "
                           r"coupling ([0-9.eE+-]+)% of ([0-9.eE+-]+) s", log)
            if m:
                dem, cfd, cpl, loop = (float(v) for v in m[-1])
                shares = "DEM %.0f %%, CFD %.0f %%, coupling %.0f %%" % (dem, cfd, cpl)
        except OSError:
            pass
        shutil.rmtree(wd, ignore_errors=True)
        return wall, loop, 0, shares
    return run


CASES = {
    "rect": ("rectangular hopper MCG 4/2/1, grid * 1 1", liggghts_case("rectangular_hopper", [])),
    "rect_z200": ("rectangular hopper MCG 4/2/1, grid * 1 1, zone passes every 200 steps",
                  liggghts_case("rectangular_hopper", ["-var", "zevery", "200"])),
    "rect_zstack": ("rectangular hopper MCG 4/2/1, grid 1 1 *",
                    liggghts_case("rectangular_hopper", ["-var", "px", "1", "-var", "pz", "*"])),
    "rect_zstack_bal": ("rectangular hopper MCG 4/2/1, grid 1 1 * + fix mcg/balance",
                        liggghts_case("rectangular_hopper", ["-var", "px", "1", "-var", "pz", "*", "-var", "balance", "1"])),
    "conical": ("conical hopper MCG 8/4/2, grid * * 1", liggghts_case("conical_hopper", [])),
    "wurster": ("Wurster tiny MCG 4/2/1 (DEM-CFD)", wurster_case()),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", default="rect,rect_zstack,rect_zstack_bal,conical,wurster")
    ap.add_argument("--tend", type=float, default=0.1, help="discharge (hoppers) / fluid time (Wurster) [s]")
    ap.add_argument("--reps", type=int, default=1)
    ap.add_argument("--ceiling", action="store_true",
                    help="also run two 1-rank copies at once: the machine's own ceiling for 2 processes")
    a = ap.parse_args()
    names = a.cases.split(",")
    for n in names:
        if n not in CASES:
            ap.error("unknown case '%s' (known: %s)" % (n, ", ".join(CASES)))
    print("machine: %s" % machine(), flush=True)
    head = "%-58s %9s %9s %8s %6s %12s %12s %5s" % ("case", "wall np1", "wall np2", "speedup", "eff",
                                                    "loop np1 [s]", "loop np2 [s]", "bal")
    if a.ceiling:
        head += " %10s %8s %9s" % ("wall 2x1", "ceiling", "eff/ceil")
    print(head, flush=True)
    for n in names:
        label, run = CASES[n]
        res = {1: [], 2: []}
        pair = []
        for _ in range(a.reps):
            for np_ in (1, 2):
                res[np_].append(run(np_, a.tend))
            if a.ceiling:
                with concurrent.futures.ThreadPoolExecutor(max_workers=2) as ex:
                    both = list(ex.map(lambda _: run(1, a.tend), range(2)))
                pair.append(max(b[0] for b in both))
        w1 = statistics.median(r[0] for r in res[1])
        w2 = statistics.median(r[0] for r in res[2])
        l1 = statistics.median(r[1] for r in res[1])
        l2 = statistics.median(r[1] for r in res[2])
        line = "%-58s %9.1f %9.1f %8.2f %5.0f%% %12.1f %12.1f %5d" % (label, w1, w2, w1 / w2, 50 * w1 / w2, l1, l2,
                                                                     res[2][-1][2])
        if a.ceiling:
            wp = statistics.median(pair)
            ceil = 2.0 * w1 / wp
            line += " %10.1f %8.2f %8.0f%%" % (wp, ceil, 100.0 * (w1 / w2) / ceil)
        print(line, flush=True)
        if res[1][-1][3] and res[2][-1][3]:  # the solver's shares (Wurster), not the ceiling's copies
            print("  time loop shares (last repetition): np1 %s; np2 %s" % (res[1][-1][3], res[2][-1][3]), flush=True)


if __name__ == "__main__":
    main()
