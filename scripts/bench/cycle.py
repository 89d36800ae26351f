#!/usr/bin/env python3
"""Cycling benchmark: a bed moving through a coarsening and a refinement zone, for many steps.

  scripts/bench/cycle.py [--nsteps 1000000] [--map hash|array|both] [--lx 0.03] [--np 1]

A periodic box (x, y, z) of spheres (d 1 mm, solid fraction 0.3, no gravity) is set moving
along x at 0.3 m/s; a coarsening zone (target 2) over the first third of x and a refinement
zone (target 1) over the last third turn it over once per passage (0.1 s, about 33,000 steps).
Every entity is born and deleted many times: the atom IDs only grow.

Printed, for each map style: steps per second (the timed run's loop time), the resident
memory of the process at the start and at the end of the timed run, the entities, the
refinements and coarsenings made, and the changes of total mass,
momentum and represented primary particles over the run. The run uses `lost error` (an
entity that leaves stops it); it passes when mass and momentum are unchanged to round-off,
the represented particles exactly, and the memory did not grow by more than the atom count
can explain. Speed is reported, never asserted.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
from bench import machine, mpi_launcher  # beside this file

SCRIPT = """atom_style    granular
atom_modify   map {map}
boundary      p p p
newton        off
communicate   single vel yes
units         si
region        domain block 0 {lx} 0 {ly} 0 {lz} units box
create_box    1 domain
neighbor      0.0003 bin
neigh_modify  delay 0
fix  m1 all property/global kn peratomtypepair 1 1000
fix  m2 all property/global kt peratomtypepair 1 1000
fix  m3 all property/global coefficientRestitution peratomtypepair 1 0.9
fix  m4 all property/global coefficientFriction peratomtypepair 1 0.3
fix  cg all mcg/factor dp 0.001 growth 0.015 lost error
pair_style  gran model hooke/cg tangential history/cg scaling l2
pair_coeff  * *
timestep    3e-6
fix  integr all nve/sphere
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.0005
fix pdd all particledistribution/discrete 15485867 1 pts 1.0
region fillr block 0 {lx} 0 {ly} 0 {lz} units box
fix ins all insert/pack seed 49979687 distributiontemplate pdd insert_every once overlapcheck yes volumefraction_region 0.3 region fillr
compute rke all erotate/sphere
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
variable pz equal mass(all)*vcm(all,z)
thermo_style custom step atoms ke c_rke f_cg[1] f_cg[2] f_cg[7] f_cg[8]
thermo 100000
run 1
velocity all set 0.3 0 0 sum yes units box
run 1000
region coa block 0 $({lx}/3) INF INF INF INF units box
region ref block $(2*{lx}/3) {lx} INF INF INF INF units box
fix coarse all mcg/coarsen region coa target 2 every 50
fix fine all mcg/refine region ref target 1 every 50
run 0 post no
print "CYCLE before $(count(all)) $(mass(all)) $(v_px) $(v_py) $(v_pz) $(f_cg[2]) $(f_cg[7]) $(f_cg[8])"
print "CYCLE timed start"
run {nsteps}
print "CYCLE after $(count(all)) $(mass(all)) $(v_px) $(v_py) $(v_pz) $(f_cg[2]) $(f_cg[7]) $(f_cg[8])"
"""


def rss_kb(pid):
    try:
        for line in open("/proc/%d/status" % pid):
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        return None
    return None


def run(binary, map_style, args):
    wd = tempfile.mkdtemp(prefix="mcgcycle-")
    with open(os.path.join(wd, "in.cycle"), "w") as f:
        f.write(SCRIPT.format(map=map_style, lx=args.lx, ly=0.006, lz=0.006, nsteps=args.nsteps))
    # unbuffered, so that the start of the timed run is seen when it happens
    cmd = ["stdbuf", "-o0", "-e0", binary, "-in", "in.cycle", "-echo", "none", "-log", "log.liggghts"]
    if args.np > 1:
        cmd = mpi_launcher(args.np) + cmd
    p = subprocess.Popen(cmd, cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    lines, mem = [], {}

    def reader():
        for raw in p.stdout:
            line = raw.decode(errors="replace")
            lines.append(line)
            if line.startswith("CYCLE timed start"):
                time.sleep(2.0)  # into the timed run
                mem["start"] = rss_kb(pid())
    def pid():
        """the LIGGGHTS process (a child of stdbuf's exec: the same pid; of mpirun: rank 0's)"""
        if args.np == 1:
            return p.pid
        try:
            kids = open("/proc/%d/task/%d/children" % (p.pid, p.pid)).read().split()
            return int(kids[0]) if kids else p.pid
        except OSError:
            return p.pid
    t = threading.Thread(target=reader)
    t.start()
    last = None
    while p.poll() is None:  # the largest resident size seen late in the run
        r = rss_kb(pid())
        if r:
            last = r
        time.sleep(1.0)
    t.join()
    out = "".join(lines)
    if p.returncode != 0:
        sys.exit("cycling run (map %s) failed:\n%s" % (map_style, out[-3000:]))
    mem["end"] = last
    vals = {}
    for tag in ("before", "after"):
        m = re.search(r"CYCLE %s (.*)" % tag, out)
        vals[tag] = [float(v) for v in m.group(1).split()]
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", out)
    loop = float(loops[-1][0])
    return vals, loop, mem


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nsteps", type=int, default=1000000)
    ap.add_argument("--map", choices=["hash", "array", "both"], default="both")
    ap.add_argument("--lx", type=float, default=0.03)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--bin", default=os.environ.get("LIGGGHTS_BIN", os.path.join(ROOT, "build", "liggghts")))
    args = ap.parse_args()
    print("machine: %s; %d steps, %d rank(s)" % (machine(), args.nsteps, args.np), flush=True)
    ok = True
    rates = {}
    for map_style in (["array", "hash"] if args.map == "both" else [args.map]):
        (b, a), loop, mem = (lambda r: ((r[0]["before"], r[0]["after"]), r[1], r[2]))(run(args.bin, map_style, args))
        n0, m0, p0, rep0 = b[0], b[1], b[2:5], b[5]
        n1, m1, p1, rep1 = a[0], a[1], a[2:5], a[5]
        pscale = m0 * 0.3
        dm = abs(m1 - m0) / m0
        dp = max(abs(p1[k] - p0[k]) for k in range(3)) / pscale
        rates[map_style] = args.nsteps / loop
        print("map %-5s: %.0f steps/s (%.1f s); entities %d -> %d; refinements %d, coarsenings %d in the run; "
              "represented primaries %d -> %d; |dm|/m %.1e; |dp|/p %.1e; resident memory %s -> %s kB"
              % (map_style, args.nsteps / loop, loop, n0, n1, a[6] - b[6], a[7] - b[7], rep0, rep1, dm, dp,
                 mem.get("start"), mem.get("end")), flush=True)
        if rep1 != rep0 or dm > 1e-12 or dp > 1e-10:
            print("  FAILED: the represented particles, mass or momentum changed", flush=True)
            ok = False
        if mem.get("start") and mem.get("end") and mem["end"] > 2 * mem["start"] + 20000:
            print("  FAILED: the resident memory grew from %d to %d kB" % (mem["start"], mem["end"]), flush=True)
            ok = False
    if len(rates) == 2:
        print("ratio hash / array steps per second: %.3f" % (rates["hash"] / rates["array"]))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
