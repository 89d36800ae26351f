#!/usr/bin/env python3
"""The Wurster coater's DEM step on its own: the 48-segment tube mesh against the one sized to
the run's finest grain (scripts/make_wurster.py tube_segments), in one invocation.

  scripts/bench/wurster_dem.py [--cases cg6,cg4,mcg6-3] [--size small] [--reps 3] [--tsettle 0.2] [--perf]

For each case the generator writes the case twice (--tube-segments 48, the mesh every run had
before, and the default) and LIGGGHTS runs the example's DEM input alone: the pour and the
settling without fluid (--tsettle seconds at dt 2e-6), which has every per-step part of the
coupled run's DEM step but the fluid forces (the walls, the counting mesh, the residence
region). Repetitions are interleaved; the medians of the loop time are compared.

--perf samples one more run of each (`perf record`, software clock) and prints the shares of
the mesh walls' code (FixWallGran::post_force_mesh, TriMesh's contact resolution, the mesh
contact history), the pair style and the rest; libc's memset, which perf cannot attribute
without frame pointers, is shown on its own. Needs `perf` (Debian linux-perf).
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
from bench import machine  # beside this file

CASES = {"cg6": ("cg", 6, 1), "cg4": ("cg", 4, 1), "cg2": ("cg", 2, 1), "mcg6-3": ("mcg", 6, 3), "mcg4-2": ("mcg", 4, 2)}
MESH = re.compile(r"FixWallGran::post_force_mesh|TriMesh::|FixContactHistoryMesh::|FixNeighlistMesh::")
PAIR = re.compile(r"PairStyles::Granular|ContactModels::")


def make_case(size, mode, l, lmin, segments):
    out = tempfile.mkdtemp(prefix="mcgwdem-")
    cmd = [sys.executable, os.path.join(ROOT, "scripts", "run_wurster.py"), "--size", size, "--mode", mode,
           "--l", str(l), "--lmin", str(lmin), "--no-run", "--out", out]
    if segments:
        cmd += ["--", "--tube-segments", str(segments)]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if p.returncode != 0:
        sys.exit("wurster_dem: case generation failed:\n" + p.stdout.decode()[-2000:])
    nseg = re.search(r"tube mesh: (\d+) segments", open(os.path.join(out, "geometry.txt")).read()).group(1)
    return out, int(nseg)


def dem_cmd(binary, wd, mode, l, lmin, tsettle):
    return [binary, "-echo", "none", "-in", "in.wurster", "-log", os.path.join(wd, "log.dem"),
            "-var", "mode", mode, "-var", "l", str(l), "-var", "lmid", "0", "-var", "lmin", str(lmin),
            "-var", "law", "sds", "-var", "tw0", "0.3", "-var", "tw1", "0.8", "-var", "out", ".",
            "-var", "tsettle", str(tsettle)]


def loop_time(binary, wd, mode, l, lmin, tsettle, prefix=()):
    p = subprocess.run(list(prefix) + dem_cmd(binary, wd, mode, l, lmin, tsettle), cwd=wd,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    text = open(os.path.join(wd, "log.dem"), errors="replace").read() if os.path.exists(os.path.join(wd, "log.dem")) else ""
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
    if p.returncode != 0 or not loops:
        sys.exit("wurster_dem: the DEM run failed in %s:\n%s" % (wd, (text or p.stdout.decode())[-2000:]))
    t, steps, atoms = loops[0]  # the pour and settling (the last 'run 0' only sets up the coupled part)
    return float(t), int(steps), int(atoms)


def shares(wd, binary, mode, l, lmin, tsettle):
    data = os.path.join(wd, "perf.data")
    loop_time(binary, wd, mode, l, lmin, tsettle, prefix=["perf", "record", "-q", "-e", "cpu-clock", "-F", "2000", "-o", data, "--"])
    rep = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "symbol", "--stdio"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL).stdout.decode(errors="replace")
    out = dict(mesh=0.0, pair=0.0, memset=0.0, rest=0.0)
    for line in rep.splitlines():
        m = re.match(r"\s*([0-9.]+)%\s+\[.\]\s+(.*)", line)
        if not m:
            continue
        pct, sym = float(m.group(1)), m.group(2)
        key = "mesh" if MESH.search(sym) else "pair" if PAIR.search(sym) else "memset" if "memset" in sym else "rest"
        out[key] += pct
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", default="cg6,cg4,mcg6-3")
    ap.add_argument("--size", default="small")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--tsettle", type=float, default=0.2)
    ap.add_argument("--perf", action="store_true")
    ap.add_argument("--keep", action="store_true", help="keep the case folders")
    ap.add_argument("--bin", default=os.environ.get("LIGGGHTS_BIN", os.path.join(ROOT, "build", "liggghts")))
    a = ap.parse_args()
    if a.perf and not shutil.which("perf"):
        sys.exit("wurster_dem: --perf needs perf (Debian: apt-get install linux-perf)")
    print("machine: %s" % machine(), flush=True)
    for name in a.cases.split(","):
        if name not in CASES:
            sys.exit("wurster_dem: unknown case %r (known: %s)" % (name, ", ".join(CASES)))
        mode, l, lmin = CASES[name]
        runs = [make_case(a.size, mode, l, lmin, 48), make_case(a.size, mode, l, lmin, 0)]
        times = {0: [], 1: []}
        for r in range(a.reps):
            for k, (wd, nseg) in enumerate(runs):
                t, steps, atoms = loop_time(a.bin, wd, mode, l, lmin, a.tsettle)
                times[k].append(t)
                print("%-7s rep %d  tube %2d segments  %8.3f s  (%d steps, %d entities, %.1f us/step)"
                      % (name, r + 1, nseg, t, steps, atoms, 1e6 * t / steps), flush=True)
        if a.perf:
            for wd, nseg in runs:
                s = shares(wd, a.bin, mode, l, lmin, a.tsettle)
                print("%-7s perf   tube %2d segments  mesh walls %4.1f %%  pair %4.1f %%  memset %4.1f %%  rest %4.1f %%"
                      % (name, nseg, s["mesh"], s["pair"], s["memset"], s["rest"]), flush=True)
        m0, m1 = statistics.median(times[0]), statistics.median(times[1])
        print("%-7s RATIO tube %d / %d segments = %.3f (medians %.3f / %.3f s)"
              % (name, runs[1][1], runs[0][1], m1 / m0, m1, m0), flush=True)
        if not a.keep:
            for wd, _ in runs:
                shutil.rmtree(wd, ignore_errors=True)


if __name__ == "__main__":
    main()
