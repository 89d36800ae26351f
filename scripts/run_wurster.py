#!/usr/bin/env python3
"""Make and run a Wurster coater case (examples/wurster_coater) with mcgDEMFoam.

  run_wurster.py --size tiny|small|paper --mode nocg|cg|mcg [--l L --lmid M --lmin F]
                 [--law sds] [--tend T] [--tw0 T0 --tw1 T1] [--out DIR] [--np N] [--no-run]
                 [--set VAR=VALUE ...] [-- extra make_wurster.py arguments]
  run_wurster.py --continue --out DIR [--tend T]     continue a run from its last checkpoint

The case folder (default out/wurster-<size>-<mode>...) receives the mesh, fields and DEM walls
from scripts/make_wurster.py, the dictionaries of the template examples/wurster_coater/case/ (the
run's values set with foamDictionary), the LIGGGHTS input of the example and
constant/couplingProperties, which passes the -var settings to LIGGGHTS. Results land in the
case folder: wurster.txt (time series), res.*.dump (residence records at the window's end),
snap.*.dump, log.mcgDEMFoam (time shares). scripts/wurster_post.py reads them.

Checkpoints: OpenFOAM writes its fields every --write seconds (0.1) and LIGGGHTS a restart
file every 0.1 s of simulated time (restart/wurster.<step>.restart). --continue restarts both
from the latest OpenFOAM time that has its LIGGGHTS restart: the rows of wurster.txt after it
are dropped, the mass counted up the tube so far is carried on, and the run goes on to --tend
(the new end time, or the old one). Each continuation appends to log.mcgDEMFoam and records
its wall time in continuations.txt.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys

from mcgtools import foam, mpi_launcher, progress

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
EXAMPLE = os.path.join(ROOT, "examples", "wurster_coater")

# reconstructed dimensions (see examples/wurster_coater/README.md)
SIZES = {
    # for this machine's ladders: about 12k particles
    "tiny": ["--vessel-diameter", "0.05", "--vessel-height", "0.16", "--tube-inner", "0.020",
             "--tube-outer", "0.024", "--tube-length", "0.08", "--plate-zones", "0.010:11,0.014:0.9,0.025:0.45",
             "--fill", "0.045", "--refine-zone", "0.036", "0.045", "--count-height", "0.04",
             "--spray-length", "0.03", "--cell", "0.0036"],
    # the reduced case: about 35k particles
    "small": ["--vessel-diameter", "0.08", "--vessel-height", "0.25", "--tube-inner", "0.030",
              "--tube-outer", "0.034", "--tube-length", "0.12", "--plate-zones", "0.015:11,0.021:0.9,0.04:0.45",
              "--fill", "0.05", "--refine-zone", "0.08", "0.05", "--count-height", "0.06"],
    # the paper's particle count (150k), dense bed 0.1 m, refinement cylinder 0.12 x 0.1 m
    "paper": ["--vessel-diameter", "0.12", "--vessel-height", "0.45", "--tube-inner", "0.050",
              "--tube-outer", "0.054", "--tube-length", "0.2", "--plate-zones", "0.025:11,0.035:0.9,0.06:0.45",
              "--fill", "0.1", "--refine-zone", "0.12", "0.1", "--count-height", "0.1"],
}

DT_DEM = 2e-6  # the DEM step of in.wurster; the CFD step is 100 of them (case/system/controlDict)


TEMPLATE = os.path.join(EXAMPLE, "case")  # the OpenFOAM dictionaries; run-specific entries set below


def write_case(a, extra):
    wd = a.out
    if os.path.exists(wd):
        shutil.rmtree(wd)
    os.makedirs(wd)
    maxgrain = min(0.002 * max(a.l, 1), 0.01)
    # the finest grain sets the tube mesh's resolution (make_wurster.tube_segments)
    finest = a.l if a.mode == "cg" else (a.lmin if a.mode == "mcg" else 1)
    gen = [sys.executable, os.path.join(HERE, "make_wurster.py"), "--out", wd, "--max-grain", "%g" % maxgrain,
           "--min-grain", "%g" % min(0.002 * max(finest, 1), maxgrain)]
    p = subprocess.run(gen + SIZES[a.size] + extra, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    sys.stdout.write(p.stdout.decode())
    if p.returncode != 0:
        sys.exit(p.returncode)
    for f in ("in.wurster", "mode.nocg.in", "mode.cg.in", "mode.mcg.in"):
        shutil.copy(os.path.join(EXAMPLE, f), wd)
    # the template's dictionaries beside the generated mesh and fields, then this run's values
    shutil.copytree(TEMPLATE, wd, dirs_exist_ok=True)
    sysd, cst = os.path.join(wd, "system"), os.path.join(wd, "constant")
    cd = os.path.join(sysd, "controlDict")
    foam.set_entry(cd, "endTime", "%g" % a.tend)
    foam.set_entry(cd, "deltaT", "%g" % (100 * DT_DEM))
    foam.set_entry(cd, "writeInterval", "%g" % a.write)
    foam.set_entry(os.path.join(sysd, "decomposeParDict"), "numberOfSubdomains", str(a.np))
    foam.set_entry(os.path.join(sysd, "decomposeParDict"), "coeffs/n", "(%d %d 1)" % split_xy(a.np))
    foam.set_entry(os.path.join(cst, "turbulenceProperties"), "simulationType",
                   "RAS" if a.turbulence == "kEpsilon" else "laminar")
    var = [("mode", a.mode), ("l", a.l), ("lmid", a.lmid), ("lmin", a.lmin), ("law", a.law), ("tw0", a.tw0),
           ("tw1", a.tw1), ("out", "."), ("tsettle", a.tsettle)]
    sets = [tuple(s.split("=", 1)) for s in a.set]
    var = [(k, v) for k, v in var if k not in dict(sets)] + sets  # --set overrides
    cp = os.path.join(cst, "couplingProperties")
    words = foam.string_list(foam.get_entry(cp, "liggghtsArguments"))
    for k, v in var:
        words += ["-var", k, str(v)]
    foam.set_entry(cp, "liggghtsArguments", foam.to_string_list(words))
    return wd


def liggghts_vars(wd):
    """the -var settings a case passes to LIGGGHTS (its couplingProperties), in order, and the
    other words of liggghtsArguments"""
    words = foam.string_list(foam.get_entry(os.path.join(wd, "constant", "couplingProperties"), "liggghtsArguments"))
    var, rest, k = [], [], 0
    while k < len(words):
        if words[k] == "-var" and k + 2 < len(words):
            var.append((words[k + 1], words[k + 2]))
            k += 3
        else:
            rest.append(words[k])
            k += 1
    return var, rest


def case_tsettle(wd):
    """the DEM-only pour time [s] a case was written with (its couplingProperties)"""
    return float(dict(liggghts_vars(wd)[0]).get("tsettle", 0.2))


def latest_checkpoint(wd, tsettle, older_than=0.0):
    """the latest OpenFOAM time folder whose LIGGGHTS restart exists: (time, time name, restart
    file); older_than [s]: only a checkpoint whose files are at least that old (a younger one
    may still be being written by a running job)"""
    import time
    times = []
    for d in os.listdir(wd):
        try:
            t = float(d)
        except ValueError:
            continue
        if t > 0 and os.path.isdir(os.path.join(wd, d)):
            times.append((t, d))
    for t, d in sorted(times, reverse=True):
        step = int(round((tsettle + t) / DT_DEM))
        f = os.path.join(wd, "restart", "wurster.%d.restart" % step)
        if os.path.exists(f) and (older_than <= 0 or time.time() - max(
                os.path.getmtime(f), os.path.getmtime(os.path.join(wd, d))) > older_than):
            return t, d, f
    return None


def continue_run(a):
    wd = os.path.abspath(a.out) if a.out else None
    if not wd or not os.path.exists(os.path.join(wd, "constant", "couplingProperties")):
        sys.exit("run_wurster: --continue needs --out, the folder of an earlier run")
    cp = os.path.join(wd, "constant", "couplingProperties")
    found = latest_checkpoint(wd, case_tsettle(wd))
    if not found:
        sys.exit("run_wurster: no OpenFOAM time folder in %s has its LIGGGHTS restart (restart/wurster.<step>.restart)" % wd)
    t, tname, rfile = found
    # the series after the checkpoint will be written again
    series = os.path.join(wd, "wurster.txt")
    rows = open(series).read().splitlines()
    keep = [r for r in rows if r.startswith("#") or not r.strip() or float(r.split()[0]) <= t + 1e-9]
    open(series, "w").write("\n".join(keep) + "\n")
    last = [r for r in keep if r.strip() and not r.startswith("#")]
    mup0 = float(last[-1].split()[1]) if last else 0.0
    # (the mass counted so far is not passed on: fix massflow/mesh restores its count from the
    # restart file; an older run's mup0 setting is dropped)
    var, rest = liggghts_vars(wd)
    var = [(k, v) for k, v in var if k not in ("cont", "restartfile", "mup0")] + [("cont", "1"), ("restartfile", os.path.relpath(rfile, wd))]
    foam.set_entry(cp, "liggghtsArguments", foam.to_string_list(rest + [w for k, v in var for w in ("-var", k, v)]))
    # later OpenFOAM times (written after the checkpoint without a restart) are removed
    for d in os.listdir(wd):
        try:
            if float(d) > t + 1e-12:
                shutil.rmtree(os.path.join(wd, d))
        except ValueError:
            pass
    if a.tend:
        foam.set_entry(os.path.join(wd, "system", "controlDict"), "endTime", "%g" % a.tend)
    print("run_wurster: continuing %s from t = %s (%s), mass up the tube so far %.6g kg" % (wd, tname, os.path.basename(rfile), mup0))
    return solve(wd, a.np, append=True)


def split_xy(n):
    """the fluid's decomposition across the vessel (x, y) for n ranks: a x b = n, a >= b, a - b least"""
    b = max(k for k in range(1, int(math.isqrt(n)) + 1) if n % k == 0)
    return n // b, b


def solve(wd, np_, append=False):
    solver = os.environ.get("MCG_DEMFOAM", os.path.join(ROOT, "build", "mcgDEMFoam"))
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    env["PWD"] = wd
    cmd = [solver]
    if np_ > 1:
        subprocess.run(["decomposePar", "-force"], cwd=wd, env=env, check=True, stdout=subprocess.DEVNULL)
        cmd = mpi_launcher(np_) + cmd + ["-parallel"]
    # the solver's output streams to log.mcgDEMFoam; progress (fluid time of endTime, time
    # left) every 30 s, in place on a terminal
    total = float(foam.get_entry(os.path.join(wd, "system", "controlDict"), "endTime"))
    rc, wall = progress.run(cmd, wd, os.path.join(wd, "log.mcgDEMFoam"), "mcgDEMFoam " + os.path.basename(wd),
                            total=total, env=env, append=append)
    with open(os.path.join(wd, "continuations.txt"), "a" if append else "w") as f:
        f.write("%s %.1f s rc %d\n" % ("continuation" if append else "first run", wall, rc))
    tail = open(os.path.join(wd, "log.mcgDEMFoam")).read().splitlines()
    shares = [l for l in tail if "time shares" in l]
    print(shares[-1] if shares else "\n".join(tail[-20:]))
    print("run_wurster: %s (rc %d)" % (wd, rc))
    return rc


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    extra = []
    if "--" in argv:
        k = argv.index("--")
        argv, extra = argv[:k], argv[k + 1:]
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--size", choices=sorted(SIZES), default="tiny")
    p.add_argument("--mode", choices=("nocg", "cg", "mcg"), default="nocg")
    p.add_argument("--l", type=int, default=1)
    p.add_argument("--lmid", type=int, default=0)
    p.add_argument("--lmin", type=int, default=1)
    p.add_argument("--law", default="sds", choices=("sds", "sds-fric", "l3", "l2"))
    p.add_argument("--tend", type=float, default=None, help="fluid time to run [s] (default 0.8)")
    p.add_argument("--tsettle", type=float, default=0.2, help="DEM-only pour before the fluid starts [s]; a multiple of 0.1 s keeps the checkpoints on OpenFOAM's write times (--continue needs that)")
    p.add_argument("--tw0", type=float, default=0.3)
    p.add_argument("--tw1", type=float, default=0.8)
    p.add_argument("--write", type=float, default=0.1, help="OpenFOAM write interval [s]")
    p.add_argument("--turbulence", choices=("kEpsilon", "laminar"), default="kEpsilon")
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--set", action="append", default=[], help="VAR=VALUE: another LIGGGHTS -var")
    p.add_argument("--out")
    p.add_argument("--no-run", action="store_true")
    p.add_argument("--continue", dest="cont", action="store_true", help="continue the run in --out")
    a = p.parse_args(argv)
    if a.cont:
        return continue_run(a)
    if a.tend is None:
        a.tend = 0.8
    if a.tsettle <= 0:
        p.error("--tsettle must be > 0")
    if a.mode == "nocg" and a.l != 1:
        p.error("--mode nocg takes no --l")
    if a.out is None:
        tag = {"nocg": "nocg", "cg": "cg%d" % a.l,
               "mcg": "mcg%d%s%d" % (a.l, "-%d-" % a.lmid if a.lmid else "-", a.lmin)}[a.mode]
        a.out = os.path.join(ROOT, "out", "wurster-%s-%s" % (a.size, tag))
    a.out = os.path.abspath(a.out)
    wd = write_case(a, extra)
    if a.no_run:
        print("run_wurster: case written to %s" % wd)
        return 0
    return solve(wd, a.np)


if __name__ == "__main__":
    sys.exit(main())
