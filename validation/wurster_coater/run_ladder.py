#!/usr/bin/env python3
"""The Wurster coater ladder (Brandt et al. 2024, section 6) on the reduced geometry.

  run_ladder.py run [--only NAME ...] [--jobs 2] [--tend T --tw0 T0 --tw1 T1] [--size tiny|small]
  run_ladder.py collect [--size S]  results.csv + figures from the runs that have finished
  run_ladder.py adopt [--revision R]   record runs that finished after their driver was stopped
  run_ladder.py pack [--size S]     archive the runs to continue them on a fresh checkout (see below)

Folders: tiny in runs/<name>/, its results here; other sizes in runs/<size>/<name>/, their
results in <size>/. A run that has a case folder but no run.json (its driver was stopped, or the
machine went away) is continued from its last checkpoint (scripts/run_wurster.py --continue), not
started again.

On a fresh checkout, where runs/ is not kept: `pack` writes
<size>/runs/<name>.tar.xz, committed, for every run folder: for a finished run the files its
analysis reads (run.json, the series, the residence dump, the solver log's lines the analysis
parses, and for the main `small` rungs the last snapshot: under 1 MB a run); for an unfinished
one its files as they are, its case and its latest checkpoint (OpenFOAM fields + LIGGGHTS
restart), from which `run` continues it. `run` and `collect` unpack an archive whose run
folder is missing.

Variants: no CG (the reference); CG l = 2, 4, 6; MCG 2/1, 4/2/1, 4/2, 6/3 with SDS scaling; the
contact-scaling study for MCG 4/2 (SDS-fric, l3, l2); zone placement: MCG 2/1 with the
refinement cylinder closer to the tube (distance of its boundary upstream of the gap, in gap
sizes). Each variant is one mcgDEMFoam run (scripts/run_wurster.py) on one core; --jobs runs
that many at once (the timings then all come from runs that shared the machine alike).

Measured per run (scripts/wurster_post.py): the mean residence time per primary in the spray
zone over the window, its distribution, the circulating mass flow up the tube over the window,
the mean entity count, DEM / CFD / coupling time shares. delta = (x - x_ref) / x_ref against
the no-CG run; t_norm = the solver's CPU time / the reference's (whole DEM-CFD run, and its DEM
part: the DEM share times the CPU time); CPU rather than wall time, because other jobs shared
the two cores at times.
Figures (PNG, committed with results.csv): snapshots.png (Fig. 11), series.png (entities and
counted mass over time), rtd.png (Fig. 13),
deviation.png (Fig. 14), laws.png (Fig. 15), placement.png (Fig. 17), cost.png (Fig. 18),
accuracy_cost.png.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import time

try:
    from mcgtools import wurster as WP
    from mcgtools.revision import git_revision
except ImportError:  # scripts/setup makes .venv know scripts/mcgtools
    sys.exit("run_ladder.py: needs the project's Python helpers: run it with .venv/bin/python (scripts/setup makes "
             "it) or with PYTHONPATH=scripts")

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))  # this checkout: its scripts, build and git

GAP = 0.01
PAPER_PLACEMENT_A = 0.09  # the paper's Fig. 17, configuration (a), circulation |delta|
# per size: vessel radius, tube outer radius, the generator's refinement cylinder (radius, height)
GEOMETRY = {"tiny": dict(R=0.025, ro=0.012, refine=(0.018, 0.045)),
            "small": dict(R=0.04, ro=0.017, refine=(0.04, 0.05))}


def run_root(size):
    return os.path.join(HERE, "runs") if size == "tiny" else os.path.join(HERE, "runs", size)


def result_dir(size):
    d = HERE if size == "tiny" else os.path.join(HERE, size)
    os.makedirs(d, exist_ok=True)
    return d


class V:
    def __init__(self, name, label, mode, l=1, lmid=0, lmin=1, law="sds", sets=(), group="main",
                 paper_res=None, paper_circ=None, paper_tdem=None, paper_n=None, zone=None, config="", gen=()):
        self.name, self.label, self.mode, self.l, self.lmid, self.lmin, self.law = name, label, mode, l, lmid, lmin, law
        self.sets, self.group = list(sets), group
        self.paper_res, self.paper_circ, self.paper_tdem, self.paper_n = paper_res, paper_circ, paper_tdem, paper_n
        self.zone = zone  # (refinement radius, height) for the placement study
        self.config = config  # its configuration's tag in the figures (the paper's a-f)
        self.gen = list(gen)  # extra make_wurster.py arguments (after the size's)


def core_variants(zone, zone_all):
    """no CG, CG 2/4/6, MCG 2/1, 4/2/1, 4/2, 6/3 (SDS) and the contact-law study for MCG 4/2, with
    the paper's values; zone: the refinement cylinder (radius, height) recorded for MCG 2/1, or,
    with zone_all, for every MCG variant"""
    zo = zone if zone_all else None
    vs = [
        V("nocg", "no CG", "nocg"),
        V("cg2", "CG 2", "cg", 2, paper_res=0.072, paper_circ=0.08),
        V("cg4", "CG 4", "cg", 4, paper_res=0.267, paper_circ=0.212),
        V("cg6", "CG 6", "cg", 6),
        V("mcg2-1", "MCG 2/1", "mcg", 2, 0, 1, paper_res=0.054, paper_circ=0.03, paper_tdem=0.57, paper_n=0.41,
          zone=zone),
        V("mcg4-2-1", "MCG 4/2/1", "mcg", 4, 2, 1, paper_res=0.09, paper_circ=0.072, paper_n=0.36, zone=zo),
        V("mcg4-2", "MCG 4/2", "mcg", 4, 0, 2, paper_res=0.126, paper_circ=0.106, paper_tdem=0.09, paper_n=0.05, zone=zo),
        V("mcg6-3", "MCG 6/3", "mcg", 6, 0, 3, paper_res=0.342, paper_circ=0.218, paper_tdem=0.045, paper_n=0.017,
          zone=zo),
    ]
    # the rows above ran with the earlier level transitions (touching pattern, threshold rule,
    # omega kept while growing); these repeat MCG 2/1 and 4/2/1 with the current defaults
    # (sibling-free pattern, relax growth rule, I omega kept)
    vs.append(V("mcg2-1-relax", "MCG 2/1, current transitions", "mcg", 2, 0, 1, group="transitions",
                paper_res=0.054, paper_circ=0.03, zone=zone))
    vs.append(V("mcg4-2-1-relax", "MCG 4/2/1, current transitions", "mcg", 4, 2, 1, group="transitions",
                paper_res=0.09, paper_circ=0.072, zone=zo))
    # no zones: fix mcg/adapt by the resolution number from the gap under the tube (defaults
    # refine_below 15, coarsen_above 40), on the ladder 2/1, beside the hand-placed MCG 2/1 (both sizes)
    vs.append(V("mcg2-1-adapt", "MCG 2/1 adaptive (N < 15)", "mcg", 2, 0, 1, sets=["adapt=1"], group="adaptive",
                paper_res=0.054, paper_circ=0.03))
    for law, pc in (("sds-fric", 0.132), ("l3", 0.138), ("l2", 0.099)):
        vs.append(V("mcg4-2-" + law, "MCG 4/2 " + law, "mcg", 4, 0, 2, law=law, group="laws", paper_circ=pc, zone=zo))
    return vs


def variants(size):
    if size == "small":
        return variants_small()
    # tiny: vessel radius 0.025, tube outer radius 0.012, fill 0.045; refinement cylinder of
    # radius 0.018 (6 mm outside the tube: the outer annulus stays coarse, as outside the
    # paper's 0.12 m cylinder) up to 0.045 (3.5 gaps above the gap), coarsening above it + 2
    # coarse grains
    vs = core_variants(GEOMETRY["tiny"]["refine"], zone_all=False)
    # zone placement: in this 0.05 m vessel the only freedom is the refinement cylinder's radius
    # and the coarsening margin; MCG 2/1 with the cylinder 4 mm outside the tube and coarsening
    # one coarse grain outside it (the outer annulus, 39 % of the bed, coarse)
    vs.append(V("mcg2-1-near", "MCG 2/1 near (r 0.016)", "mcg", 2, 0, 1, sets=["refr=0.016", "cmargin=1"],
                group="placement", zone=(0.016, 0.045)))
    # the earlier transitions (touching pattern, the paper's threshold rule, omega kept) with
    # the current code: beside mcg4-2-1-relax, it tells the transitions' effect on MCG 4/2/1
    # from that of everything else that changed since the earlier mcg4-2-1 ran
    vs.append(V("mcg4-2-1-old", "MCG 4/2/1, earlier transitions, current code", "mcg", 4, 2, 1,
                sets=["grule=threshold", "gspin=omega", "pattern=touching", "lost=warn"], group="transitions",
                paper_res=0.09, paper_circ=0.072))
    # one earlier transition at a time, the rest current (as the hopper's ablation)
    for tag, label, sets in (("pattern", "touching pattern only", ["pattern=touching", "lost=warn"]),
                             ("rule", "threshold rule only", ["grule=threshold", "lost=warn"]),
                             ("spin", "omega kept only", ["gspin=omega"])):
        vs.append(V("mcg4-2-1-abl-" + tag, "MCG 4/2/1, " + label, "mcg", 4, 2, 1, sets=sets, group="transitions",
                    paper_res=0.09, paper_circ=0.072))
    # the relax rule at faster growth rates (the example's is 0.1 % of the diameter per collision time)
    # (names as the hopper's: rate3 = 0.3 %, rate10 = 1 %)
    for tag, g in (("rate3", "0.003"), ("rate10", "0.01")):
        vs.append(V("mcg4-2-1-" + tag, "MCG 4/2/1, relax at rate %g %%" % (100 * float(g)),
                    "mcg", 4, 2, 1, sets=["grate=" + g], group="transitions", paper_res=0.09, paper_circ=0.072))
    # which part of MCG 4/2/1's bed costs its circulation against MCG 2/1. Here MCG 4/2/1 pours
    # at l = 2 and its cylinder (r 0.018) leaves an l = 2 ring at the wall that MCG 2/1 (poured
    # at l = 1) has at l = 1; the small vessel's layout (the cylinder the whole vessel) has no
    # ring. wide: the cylinder the whole vessel (the small layout: the l = 2 band above 0.6 of
    # the cylinder's height and l = 4 above the bed remain); wide-allfine: the same with the
    # cylinder at l = 1 to 1 mm below its top (only the coarsening to l = 4 above the bed remains)
    R, hz = GEOMETRY["tiny"]["R"], GEOMETRY["tiny"]["refine"][1]
    vs.append(V("mcg4-2-1-wide", "MCG 4/2/1, cylinder the whole vessel", "mcg", 4, 2, 1,
                sets=["refr=%g" % R], group="transitions", paper_res=0.09, paper_circ=0.072, zone=(R, hz)))
    vs.append(V("mcg4-2-1-wide-allfine", "MCG 4/2/1, cylinder the whole vessel, l = 1 to its top", "mcg", 4, 2, 1,
                sets=["refr=%g" % R, "zr2=%g" % (hz - 0.001)], group="transitions", paper_res=0.09, paper_circ=0.072,
                zone=(R, hz)))
    # wide-count: wide with the counting disk 4 mm above the coarsening height (0.065 m), where
    # the small vessel's disk lies (0.07 m against 0.066 m); here it lies 11 mm below (0.05 m).
    # The same run otherwise: what the count plane's place does to the measured circulation
    vs.append(V("mcg4-2-1-wide-count", "MCG 4/2/1, cylinder the whole vessel, counted in the coarsening", "mcg",
                4, 2, 1, sets=["refr=%g" % R], group="transitions", paper_res=0.09, paper_circ=0.072, zone=(R, hz),
                gen=["--count-height", "0.055"]))
    # no CG counted at both heights in one run (the disk at 0.05 m and a second at 0.065 m,
    # count2.txt): what the count plane's height does without any coarsening
    vs.append(V("nocg-count2", "no CG, a second disk at 0.065 m", "nocg", 1, 0, 1, group="transitions",
                gen=["--count-height2", "0.055"]))
    # wide again with both disks and the downward counts at each (count2.txt): the same run as
    # wide and wide-count, whose net fluxes (up - down) must agree between the two heights
    vs.append(V("mcg4-2-1-wide-count2", "MCG 4/2/1, cylinder the whole vessel, both disks", "mcg", 4, 2, 1,
                sets=["refr=%g" % R, "cplace=lower_tag"], group="transitions", paper_res=0.09, paper_circ=0.072,
                zone=(R, hz), gen=["--count-height2", "0.055"]))
    # the same with bundled grains placed at a partner drawn per pair (fix mcg/coarsen place
    # random, the default since): the two disks must now read alike
    vs.append(V("mcg4-2-1-wide-rand", "MCG 4/2/1, cylinder the whole vessel, both disks, random placement", "mcg",
                4, 2, 1, sets=["refr=%g" % R], group="transitions", paper_res=0.09, paper_circ=0.072, zone=(R, hz),
                gen=["--count-height2", "0.055"]))
    return vs


def variants_small():
    """small: vessel radius 0.04, tube outer radius 0.017, fill 0.05. The MCG runs use the
    generator's refinement cylinder, the whole vessel up to the fill height (as the paper's
    0.12 x 0.1 m cylinder spans its dense bed), coarsening 2 coarse grains above it. The
    placement study (paper Fig. 16 a-f, MCG 4/2) moves the cylinder's top and side towards the
    gap; its configuration (a) is the main MCG 4/2 run."""
    z = GEOMETRY["small"]["refine"]
    vs = core_variants(z, zone_all=True)
    next(v for v in vs if v.name == "mcg4-2").config = "a"
    dcoarse = 4 * 0.002  # an l = 4 grain
    # (b) the cylinder half the bed high, coarsening around the tube above it but inside the
    # tube only above the bed (the paper: after the spray zone); (c) 1.5 gaps of the tube's
    # side; (d) both; (e) 0.9 gaps of the side; (f) 0.9 gaps of the side, 1 gap above the gap.
    # A narrower cylinder coarsens the outer ring, beyond half a coarse grain (4 mm) outside it
    # (cmargin 0.5; with the default 2 coarse grains the ring would lie outside the vessel for
    # every radius here and the cylinder's side would change nothing: the bed is poured at
    # lmin), while the coarsening height stays 2 coarse grains above the cylinder (zc).
    for name, rz, hz, paper in (("b", 0.04, 0.03, 0.108), ("c", 0.032, 0.05, 0.106), ("d", 0.032, 0.03, 0.118),
                                ("e", 0.026, 0.05, 0.139), ("f", 0.026, 0.02, 0.166)):
        sets = ["refr=%g" % rz, "refh=%g" % hz]
        if rz < GEOMETRY["small"]["R"] - 1e-9:
            sets += ["cmargin=0.5", "zc=%g" % (hz + 2 * dcoarse)]
        if hz < z[1]:
            sets.append("zct=%g" % (z[1] + dcoarse))
        vs.append(V("mcg4-2-z" + name, "MCG 4/2 (%s)" % name, "mcg", 4, 0, 2, sets=sets, group="placement",
                    paper_circ=paper, zone=(rz, hz), config=name))
    return vs


def zone_distance(rz, hz, ro=0.012, R=0.025):
    """distance of the refinement zone's boundary upstream of the gap (z < GAP under the tube
    of outer radius ro), in gap sizes: down the annulus (hz - GAP) or, for a cylinder narrower
    than the vessel, inward from its side (rz - ro)"""
    d = hz - GAP
    if rz < R - 1e-9:
        d = min(d, rz - ro)
    return d / GAP


def variant_command(v, a, out):
    cmd = [sys.executable, os.path.join(ROOT, "scripts", "run_wurster.py"), "--size", a.size, "--mode", v.mode,
           "--l", str(v.l), "--lmid", str(v.lmid), "--lmin", str(v.lmin), "--law", v.law, "--tend", str(a.tend),
           "--tw0", str(a.tw0), "--tw1", str(a.tw1), "--out", out]
    for s in v.sets:
        cmd += ["--set", s]
    if v.gen:
        cmd += ["--"] + v.gen
    return cmd


def started(out):
    """a case folder whose run was stopped: it has a LIGGGHTS restart to continue from"""
    rdir = os.path.join(out, "restart")
    return os.path.isdir(rdir) and any(f.endswith(".restart") for f in os.listdir(rdir))


def run_variant(v, a):
    out = os.path.join(run_root(a.size), v.name)
    cmd = variant_command(v, a, out)
    if started(out):
        cmd = [sys.executable, os.path.join(ROOT, "scripts", "run_wurster.py"), "--continue", "--out", out,
               "--tend", str(a.tend)]
    t0 = time.time()
    # the driver's output (progress every 30 s) streams to runs/.../<name>.progress.txt
    os.makedirs(run_root(a.size), exist_ok=True)
    log = open(progress_path(a.size, v.name), "a")
    p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
    log.close()
    return p, t0, out, cmd


def progress_path(size, name):
    return os.path.join(run_root(size), name + ".progress.txt")


def last_line(path):
    try:
        lines = [l for l in open(path, errors="replace").read().splitlines() if l.strip()]
    except OSError:
        return ""
    return lines[-1] if lines else ""


def busy(pids):
    """slots taken by processes started outside this invocation (--busy-while PID ...)"""
    return sum(1 for p in pids or [] if os.path.exists("/proc/%d" % p))


def cmd_run(a):
    for v in variants(a.size):
        unpack(a.size, v.name)
    todo = [v for v in variants(a.size) if (not a.only or v.name in a.only)
            and not os.path.exists(os.path.join(run_root(a.size), v.name, "run.json"))]
    if a.only:  # in the order given: the first --jobs names start together
        todo.sort(key=lambda v: a.only.index(v.name))
    running = []
    rev = git_revision(ROOT)
    ntotal, nstarted, t_report = len(todo), 0, time.time()
    while todo or running:
        while todo and len(running) + busy(a.busy_while) < a.jobs:
            v = todo.pop(0)
            p, t0, out, cmd = run_variant(v, a)
            running.append((v, p, t0, out, cmd))
            nstarted += 1
            print("ladder: started %s (%d of %d; progress in %s)" % (v.name, nstarted, ntotal,
                  os.path.relpath(progress_path(a.size, v.name), ROOT)), flush=True)
        time.sleep(5)
        if time.time() - t_report > 300:  # every 5 minutes: where each running variant is
            t_report = time.time()
            for v, *_ in running:
                print("ladder: %s" % (last_line(progress_path(a.size, v.name)) or v.name + ": starting"), flush=True)
        for item in list(running):
            v, p, t0, out, cmd = item
            if p.poll() is None:
                continue
            running.remove(item)
            wall = time.time() - t0
            text = open(progress_path(a.size, v.name), errors="replace").read()
            segments = continuation_walls(out)
            if segments:  # a continued run: the solver's clock over all its segments (a segment
                # stopped from outside, when the machine went away, is not in continuations.txt)
                wall = WP.solver_cpu(os.path.join(out, "log.mcgDEMFoam"), clock="ClockTime")
            cmd = variant_command(v, a, out)
            meta = dict(name=v.name, wall_s=wall, rc=p.returncode, revision=rev, segments=len(segments) or 1,
                        command=" ".join(["python3"] + [os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in cmd[1:]]),
                        finished=time.strftime("%Y-%m-%d %H:%M:%S"), tend=a.tend, tw0=a.tw0, tw1=a.tw1, size=a.size)
            os.makedirs(out, exist_ok=True)
            json.dump(meta, open(os.path.join(out, "run.json"), "w"), indent=1)
            print("ladder: %s finished rc %d in %.0f s\n%s" % (v.name, p.returncode, wall, text[-400:]), flush=True)


def archive_path(size, name):
    """<size>/runs/<name>.tar.xz (tiny too: its run folders live in runs/, which is not kept)"""
    return os.path.join(HERE, size, "runs", name + ".tar.xz")


def unpack(size, name):
    """restore runs/<size>/<name> from its committed archive, if the folder is missing"""
    out = os.path.join(run_root(size), name)
    arc = archive_path(size, name)
    if os.path.exists(out) or not os.path.exists(arc):
        return
    import tarfile
    os.makedirs(run_root(size), exist_ok=True)
    with tarfile.open(arc) as tf:
        tf.extractall(run_root(size))
    print("ladder: unpacked %s" % os.path.relpath(arc, ROOT))


# the text files of a run that name absolute paths (of the checkout it ran in): archived with
# the prefix up to the project's top-level folders cut off
LOGS = ("log.mcgDEMFoam", "log.liggghts", "continuations.txt", "geometry.txt")
ABS_PREFIX = re.compile(rb"(?<![\w.])/[^\s\"']*?/(?=(?:validation|build|scripts|examples|src-plugin)/)")


# the solver log's lines the analysis parses (mcgtools/wurster.py: time steps, solver times,
# time shares; adopt: End) and the loop times and coupling parts of the cost table
LOG_KEEP = re.compile(rb"^(Time = [\d.e+-]+\s*$|End$)|ExecutionTime = |time shares|Loop time of|coupling's parts")


def keep_log_lines(data):
    """the banner (up to its first '// * * *' line) and the lines of LOG_KEEP"""
    out, banner = [], True
    for line in data.splitlines(True):
        if banner:
            out.append(line)
            banner = not line.startswith(b"// * * *")
        elif LOG_KEEP.search(line.rstrip(b"\n")):
            out.append(line)
    return b"".join(out)


def pack(a):
    """archive each run folder of this size (--only: these; see the module's doc); of a running
    job the latest checkpoint at least a minute old"""
    import glob
    import io
    import re
    import tarfile
    import run_wurster as RW  # scripts/ is on the path (see the imports)
    for v in variants(a.size):
        d = os.path.join(run_root(a.size), v.name)
        if not os.path.isdir(d) or (a.only and v.name not in a.only):
            continue
        finished = os.path.exists(os.path.join(d, "run.json"))
        # a finished run keeps what the analysis reads (run.json, wurster.txt, count2.txt, the
        # residence dump, the solver log's lines of LOG_KEEP; the last snapshot for the main
        # small rungs' snapshots.png); one still running what it needs to go on
        names = ["run.json", "continuations.txt", "wurster.txt", "count2.txt", "geometry.txt", "log.mcgDEMFoam", "log.liggghts"]
        if finished:
            names = ["run.json", "wurster.txt", "count2.txt", "log.mcgDEMFoam"]
        files = [n for n in names if os.path.exists(os.path.join(d, n))]
        files += [os.path.basename(f) for f in glob.glob(os.path.join(d, "res.*.dump"))]
        snaps = sorted(glob.glob(os.path.join(d, "snap.*.dump")), key=lambda f: int(re.findall(r"(\d+)", f)[-1]))
        if not finished or (a.size == "small" and getattr(v, "group", None) == "main"):
            files += [os.path.basename(f) for f in snaps[-1:]]
        state = "finished"
        if not finished:
            found = RW.latest_checkpoint(d, RW.case_tsettle(d), older_than=60)
            if found is None:
                print("pack: %s has no checkpoint yet" % v.name)
                continue
            _, tname, rfile = found
            state = "checkpoint t = %s" % tname
            files += ["0", "constant", "system", "meshes", tname, os.path.join("restart", os.path.basename(rfile))]
            files += [n for n in os.listdir(d) if n.endswith(".in") or n.startswith("in.")]
        arc = archive_path(a.size, v.name)
        os.makedirs(os.path.dirname(arc), exist_ok=True)
        with tarfile.open(arc + ".tmp", "w:xz") as tf:
            for f in sorted(set(files)):
                path = os.path.join(d, f)
                if f in LOGS:  # the logs name this checkout's absolute paths: keep them relative
                    data = ABS_PREFIX.sub(b"", open(path, "rb").read())
                    if finished and f == "log.mcgDEMFoam":
                        data = keep_log_lines(data)
                    info = tf.gettarinfo(path, arcname=os.path.join(v.name, f))
                    info.size = len(data)
                    tf.addfile(info, io.BytesIO(data))
                else:
                    tf.add(path, arcname=os.path.join(v.name, f))
        os.replace(arc + ".tmp", arc)
        print("pack: %s (%s): %s, %.1f MB" % (v.name, state, os.path.relpath(arc, ROOT), os.path.getsize(arc) / 1e6))


def continuation_walls(out):
    """wall times [s] of a run's segments that ran to their end (scripts/run_wurster.py writes
    continuations.txt); a segment stopped from outside is not in it"""
    path = os.path.join(out, "continuations.txt")
    if not os.path.exists(path):
        return []
    import re
    return [float(m.group(1)) for m in (re.search(r" ([\d.]+) s rc", l) for l in open(path)) if m]


def adopt(a):
    """write run.json for runs that finished without this driver watching them (it was
    stopped while they ran): wall time = the solver's clock over its segments"""
    rev = git_revision(ROOT)
    for v in variants(a.size):
        d = os.path.join(run_root(a.size), v.name)
        log = os.path.join(d, "log.mcgDEMFoam")
        if os.path.exists(os.path.join(d, "run.json")) or not os.path.exists(log):
            continue
        text = open(log, errors="replace").read()
        if "\nEnd\n" not in text:
            print("adopt: %s has not finished" % v.name)
            continue
        wall = WP.solver_cpu(log, clock="ClockTime")
        cmd = ["python3", "scripts/run_wurster.py", "--size", a.size, "--mode", v.mode, "--l", str(v.l), "--lmid",
               str(v.lmid), "--lmin", str(v.lmin), "--law", v.law, "--tend", str(a.tend), "--tw0", str(a.tw0),
               "--tw1", str(a.tw1), "--out", os.path.relpath(d, ROOT)] + sum((["--set", s_] for s_ in v.sets), []) \
            + (["--"] + v.gen if v.gen else [])
        meta = dict(name=v.name, wall_s=wall, rc=0, revision=a.revision or rev, command=" ".join(cmd),
                    finished=time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(os.path.getmtime(log))),
                    tend=a.tend, tw0=a.tw0, tw1=a.tw1, size=a.size, note="adopted: the driver was stopped while it ran")
        json.dump(meta, open(os.path.join(d, "run.json"), "w"), indent=1)
        print("adopt: %s (%.0f s)" % (v.name, wall))


def collect(a):
    rows = []
    for v in variants(a.size):
        unpack(a.size, v.name)
        d = os.path.join(run_root(a.size), v.name)
        if not os.path.exists(os.path.join(d, "run.json")):
            continue
        meta = json.load(open(os.path.join(d, "run.json")))
        r = WP.analyse(d, meta["tw0"], meta["tw1"])
        r.update(meta)
        r["v"] = v
        rows.append(r)
    return rows


def carried(size, rows):
    """the rows of the committed results.csv for the variants that have no run folder here (not
    kept, no archive: the earlier tiny runs), in the ladder's order, to be written again as
    they were"""
    path = os.path.join(result_dir(size), "results.csv")
    if not os.path.exists(path):
        return {}
    have = {r["name"] for r in rows}
    with open(path, newline="") as f:
        old = {r[0]: r for r in csv.reader(line for line in f if not line.startswith("#")) if r and r[0] != "name"}
    return {v.name: old[v.name] for v in variants(size) if v.name not in have and v.name in old}


def carried_ref(row):
    """the reference's numbers from its results.csv row (for the deltas of the new rows)"""
    num = lambda i: float(row[i]) if row[i] not in ("", "nan") else float("nan")
    cpu, dem = num(17), num(19)
    return {"name": row[0], "mean_residence_s": 1e-3 * num(5), "circulation_kg_s": 1e-3 * num(8),
            "entities_mean": num(13), "cpu_s": cpu, "dem": dem / cpu if cpu else float("nan")}


def write_csv(rows, argv, size="tiny", kept=None):
    kept = kept or {}
    ref = next((r for r in rows if r["name"] == "nocg"), None)
    if ref is None and "nocg" in kept:
        ref = carried_ref(kept["nocg"])
    path = os.path.join(result_dir(size), "results.csv")
    with open(path, "w", newline="") as f:
        f.write("# Wurster coater ladder (reduced geometry; see README.md). Made by: validation/wurster_coater/"
                "run_ladder.py %s%s\n" % (" ".join(argv), "; the rows %s as they were in the earlier results.csv "
                                           "(their run folders are not kept)" % ", ".join(kept) if kept else ""))
        w = csv.writer(f)
        w.writerow(["name", "label", "group", "law", "t_reached_s", "mean_residence_ms", "delta_residence",
                    "paper_delta_residence", "circulation_g_s", "circulation_err_g_s", "delta_circulation",
                    "paper_delta_circulation", "fraction_never_in_zone", "entities_mean", "n_norm", "paper_n_norm",
                    "wall_s", "cpu_s", "t_norm", "dem_cpu_s", "t_dem_norm", "paper_t_dem_norm", "cfd_share", "coupling_share",
                    "zone_distance_gaps", "revision", "command", "circulation2_g_s", "circulation2_err_g_s",
                    "down1_g_s", "down2_g_s"])
        order = [v.name for v in variants(size)]
        for r in sorted(rows + list(kept.values()), key=lambda r: order.index(r[0] if isinstance(r, list) else r["name"])):
            if isinstance(r, list):  # carried over
                w.writerow(r)
                continue
            v = r["v"]
            dem = r.get("dem", float("nan")) * r.get("cpu_s", float("nan"))

            def rel(key):
                if ref is None or key not in r or key not in ref or ref[key] == 0:
                    return float("nan")
                return (r[key] - ref[key]) / ref[key]
            refdem = ref.get("dem", float("nan")) * ref.get("cpu_s", float("nan")) if ref else float("nan")
            command = r["command"].split(" ", 1)
            command = "python3 " + command[1] if command[0].endswith("python3") else r["command"]
            w.writerow([v.name, v.label, v.group, v.law, "%.3f" % r["t_end"],
                        "%.3f" % (1e3 * r.get("mean_residence_s", float("nan"))), "%.3f" % rel("mean_residence_s"),
                        v.paper_res if v.paper_res is not None else "",
                        "%.3f" % (1e3 * r.get("circulation_kg_s", float("nan"))),
                        "%.3f" % (1e3 * r.get("circulation_err", float("nan"))), "%.3f" % rel("circulation_kg_s"),
                        v.paper_circ if v.paper_circ is not None else "",
                        "%.3f" % r.get("fraction_zero", float("nan")), "%.0f" % r.get("entities_mean", float("nan")),
                        "%.3f" % (r.get("entities_mean", float("nan")) / ref["entities_mean"]) if ref and "entities_mean" in ref else "",
                        v.paper_n if v.paper_n is not None else "",
                        "%.0f" % r["wall_s"], "%.0f" % r.get("cpu_s", float("nan")),
                        "%.3f" % (r["cpu_s"] / ref["cpu_s"]) if ref else "",
                        "%.0f" % dem, "%.3f" % (dem / refdem) if ref else "",
                        v.paper_tdem if v.paper_tdem is not None else "",
                        "%.3f" % r.get("cfd", float("nan")), "%.3f" % r.get("coupling", float("nan")),
                        "%.2f" % zone_distance(*v.zone, **zone_geometry(size)) if v.zone else "", r["revision"], command]
                       # a second disk (count2.txt): its upward count, and the downward ones at both
                       + ["%.3f" % (1e3 * r[k]) if k in r else "" for k in ("circulation2_kg_s", "circulation2_err",
                                                                             "down1_kg_s", "down2_kg_s")])
    print("wrote %s" % path)
    return ref


def zone_geometry(size):
    g = GEOMETRY.get(size, GEOMETRY["tiny"])
    return dict(ro=g["ro"], R=g["R"])


def plots(rows, ref, size="tiny"):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not available: no figures (use .venv/bin/python)")
        return
    import numpy as np

    def save(fig, name):
        fig.tight_layout()
        fig.savefig(os.path.join(result_dir(size), name), dpi=110)
        plt.close(fig)
        print("wrote %s" % os.path.join(result_dir(size), name))

    main = [r for r in rows if r["v"].group == "main"]

    def delta(r, key):
        return (r[key] - ref[key]) / ref[key] if ref and key in r and key in ref else float("nan")

    # snapshots coloured by CG factor (Fig. 11): a slab |y| < 5 mm of the last snapshot
    import glob
    import re
    fig, axes = plt.subplots(1, max(len(main), 1), figsize=(2.0 * max(len(main), 1), 4.2), sharey=True, squeeze=False)
    for ax, r in zip(axes[0], main):
        snaps = sorted(glob.glob(os.path.join(r["case"], "snap.*.dump")), key=lambda p: int(re.findall(r"(\d+)", p)[-1]))
        if snaps:
            cols, data = WP.read_dump(snaps[-1])
            ix, iy, iz, il = cols.index("x"), cols.index("y"), cols.index("z"), cols.index("f_cgFactor")
            sel = [d for d in data if abs(d[iy]) < 0.005]
            sc = ax.scatter([d[ix] for d in sel], [d[iz] for d in sel], c=[d[il] for d in sel],
                            s=[1.5 * d[il] ** 2 for d in sel], cmap="viridis",
                            vmin=1, vmax=6)
        ax.set_title(r["v"].label, fontsize=8)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]", fontsize=7)
        ax.tick_params(labelsize=6)
    axes[0][0].set_ylabel("z [m]")
    if main:
        fig.colorbar(sc, ax=axes[0].tolist(), label="CG factor", shrink=0.6)
    fig.savefig(os.path.join(result_dir(size), "snapshots.png"), dpi=110)
    plt.close(fig)

    # entity counts and circulation over time
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    for r in main:
        ser = WP.series(r["case"])
        axes[0].plot([q[0] for q in ser], [q[2] for q in ser], label=r["v"].label)
        axes[1].plot([q[0] for q in ser], [1e3 * q[1] for q in ser], label=r["v"].label)
    axes[0].set_yscale("log")
    axes[0].set_xlabel("fluid time [s]")
    axes[0].set_ylabel("entities")
    axes[1].set_xlabel("fluid time [s]")
    axes[1].set_ylabel("mass counted up the tube [g]")
    for ax in axes:
        ax.axvspan(rows[0]["tw0"], rows[0]["tw1"], color="0.92")
    axes[1].legend(fontsize=7)
    save(fig, "series.png")

    # residence time distributions (Fig. 13)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for r in main:
        if "rtd" in r:
            t = 1e3 * r["rtd_bin_s"] * (np.arange(len(r["rtd"])) + 0.5)
            ax.plot(t, r["rtd"], label="%s (zero: %.2f)" % (r["v"].label, r["fraction_zero"]),
                    lw=2.2 if r["name"] == "nocg" else 1.2, color="k" if r["name"] == "nocg" else None)
    ax.set_xlabel("residence time in the spray zone over the window [ms]")
    ax.set_ylabel("fraction of primary particles per 2 ms bin")
    ax.legend(fontsize=7)
    save(fig, "rtd.png")

    # deviations (Fig. 14), ours beside the paper's
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    others = [r for r in main if r["name"] != "nocg"]
    x = np.arange(len(others))
    for ax, key, pk, title in ((axes[0], "mean_residence_s", "paper_res", "mean residence time"),
                               (axes[1], "circulation_kg_s", "paper_circ", "circulating mass flow")):
        ax.bar(x - 0.2, [delta(r, key) for r in others], 0.4, label="this reduced case")
        ax.bar(x + 0.2, [getattr(r["v"], pk) if getattr(r["v"], pk) is not None else 0 for r in others], 0.4,
               label="paper (|delta|)", color="0.6")
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xticks(x)
        ax.set_xticklabels([r["v"].label for r in others], rotation=30, fontsize=7)
        ax.set_ylabel("delta vs no CG")
        ax.set_title(title)
        ax.legend(fontsize=7)
    save(fig, "deviation.png")

    def circ_err(r):
        """standard error of delta circulation: the run's and the reference's block errors"""
        if not ref or "circulation_err" not in r or "circulation_err" not in ref:
            return float("nan")
        q = r["circulation_kg_s"] / ref["circulation_kg_s"]
        return math.hypot(r["circulation_err"], q * ref["circulation_err"]) / ref["circulation_kg_s"]

    # contact scaling laws for MCG 4/2 (Fig. 15): both measures, ours beside the paper's
    laws = [r for r in rows if r["name"] == "mcg4-2"] + [r for r in rows if r["v"].group == "laws"]
    if laws:
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
        x = np.arange(len(laws))
        for ax, key, pk, title in ((axes[0], "mean_residence_s", "paper_res", "mean residence time"),
                                   (axes[1], "circulation_kg_s", "paper_circ", "circulating mass flow")):
            err = [circ_err(r) for r in laws] if key == "circulation_kg_s" else None
            ax.bar(x - 0.2, [delta(r, key) for r in laws], 0.4, yerr=err, capsize=3, label="this reduced case")
            ax.bar(x + 0.2, [getattr(r["v"], pk) or 0 for r in laws], 0.4, color="0.6", label="paper (|delta|)")
            ax.set_xticks(x)
            ax.set_xticklabels([r["v"].law for r in laws])
            ax.axhline(0, color="k", lw=0.6)
            ax.set_ylabel("delta vs no CG")
            ax.set_title("MCG 4/2 contact scaling: " + title, fontsize=9)
            ax.legend(fontsize=7)
        save(fig, "laws.png")

    # zone placement (Fig. 17)
    base = "mcg4-2" if size == "small" else "mcg2-1"  # the variant whose zones the study moves
    pl = [r for r in rows if r["v"].zone and (r["v"].group == "placement" or r["v"].name == base)]
    if pl:
        # two panels: the circulation (with the paper's) and the residence time, whose plugs
        # (x 10) would flatten the circulation on one axis
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 3.8))
        dist = [zone_distance(*r["v"].zone, **zone_geometry(size)) for r in pl]
        ax.errorbar(dist, [delta(r, "circulation_kg_s") for r in pl], yerr=[circ_err(r) for r in pl], fmt="o",
                    capsize=3, label="this reduced case")
        ax2.plot(dist, [delta(r, "mean_residence_s") for r in pl], "s", color="C1", label="this reduced case")
        if size == "small":
            # the paper's Fig. 17: (a) 0.09; its main-ladder MCG 4/2 (0.106) is its configuration (c)
            ax.plot(dist, [-(PAPER_PLACEMENT_A if r["name"] == base else r["v"].paper_circ) for r in pl], "x",
                    color="0.4", label="paper (-|delta|)")
        title = "MCG 4/2" if size == "small" else "MCG 2/1"
        for a_, what in ((ax, "circulating mass flow"), (ax2, "mean residence time")):
            a_.axhline(0, color="k", lw=0.6)
            a_.set_xlabel("refinement zone boundary upstream of the gap [gap sizes]")
            a_.set_ylabel("delta vs no CG")
            a_.set_title("%s zone placement: %s" % (title, what), fontsize=9)
            a_.legend(fontsize=7)
        ax2.set_yscale("symlog", linthresh=1.0)
        for d, r in zip(dist, pl):
            name = r["v"].config
            lab = "(%s) %.3f" % (name, r["entities_mean"] / ref["entities_mean"]) if ref else name
            ax.annotate(lab, (d, delta(r, "circulation_kg_s")), fontsize=6, xytext=(4, 2 + 8 * (name in ("d", "f"))),
                        textcoords="offset points")
            ax2.annotate("(%s)" % name, (d, delta(r, "mean_residence_s")), fontsize=6, xytext=(4, 2),
                         textcoords="offset points")
        ax.text(0.02, 0.02, "label: (configuration) entities / no CG", transform=ax.transAxes, fontsize=6)
        save(fig, "placement.png")

    # cost (Fig. 18) and accuracy against cost
    if ref:
        fig, ax = plt.subplots(figsize=(7, 3.8))
        x = np.arange(len(others))
        refdem = ref["dem"] * ref["cpu_s"]
        ax.bar(x - 0.27, [r["cpu_s"] / ref["cpu_s"] for r in others], 0.27, label="DEM-CFD time")
        ax.bar(x, [r["dem"] * r["cpu_s"] / refdem for r in others], 0.27, label="DEM time")
        ax.bar(x + 0.27, [r["entities_mean"] / ref["entities_mean"] for r in others], 0.27, label="entities")
        ax.set_xticks(x)
        ax.set_xticklabels([r["v"].label for r in others], rotation=30, fontsize=7)
        ax.set_ylabel("normalised by no CG")
        ax.legend(fontsize=7)
        save(fig, "cost.png")
        fig, ax = plt.subplots(figsize=(5.5, 4))
        # the main ladder labelled, one colour per run; the MCG 4/2 studies (laws, placement) as
        # grey markers with a short tag, since they sit in one cluster around MCG 4/2
        marker = {"laws": "s", "placement": "D"}
        for r in [q for q in rows if q["name"] != "nocg"]:
            dd = max(abs(delta(r, "circulation_kg_s")), abs(delta(r, "mean_residence_s")))
            # a run that blocks (|delta| of 1, or a plug's residence far above) is drawn at 1
            x, label = r["cpu_s"] / ref["cpu_s"], r["v"].label
            if dd > 1.0:
                label += " (%.1f)" % dd
            if r["v"].group == "main":
                ax.plot(x, min(dd, 1.0), "^" if dd >= 0.999 else "o")
                ax.annotate(label, (x, min(dd, 1.0)), fontsize=6, xytext=(4, 2), textcoords="offset points")
            else:
                tag = r["v"].law if r["v"].group == "laws" else (r["v"].config or r["name"])
                ax.plot(x, min(dd, 1.0), marker.get(r["v"].group, "x"), color="0.55", ms=4)
                ax.annotate(tag, (x, min(dd, 1.0)), fontsize=5, color="0.4", xytext=(-8, -7),
                            textcoords="offset points")
        for g, m in marker.items():
            if any(r["v"].group == g for r in rows):
                ax.plot([], [], m, color="0.55", ms=4, label="MCG 4/2 " + ("contact laws" if g == "laws" else "zone placement"))
        if any(r["v"].group in marker for r in rows):
            ax.legend(fontsize=6, loc="lower left")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(top=1.5)
        ax.set_xlabel("DEM-CFD time / no CG")
        ax.set_ylabel("max |delta| (residence, circulation); blocked: 1")
        save(fig, "accuracy_cost.png")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=("run", "collect", "adopt", "pack"))
    p.add_argument("--revision", help="adopt: the revision the adopted runs ran at")
    p.add_argument("--only", nargs="*", help="run these variants only, in this order")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--busy-while", type=int, nargs="*", help="PIDs of runs started before that hold a slot")
    p.add_argument("--size", choices=sorted(GEOMETRY), default="tiny")
    p.add_argument("--tend", type=float, default=1.2)
    p.add_argument("--tw0", type=float, default=0.3)
    p.add_argument("--tw1", type=float, default=1.2)
    a = p.parse_args(argv)
    unknown = sorted(set(a.only or []) - {v.name for v in variants(a.size)})
    if unknown:
        p.error("--only: no variant %s in size %s (known: %s)"
                % (", ".join(unknown), a.size, " ".join(v.name for v in variants(a.size))))
    if a.what == "run":
        cmd_run(a)
    if a.what == "adopt":
        adopt(a)
    if a.what == "pack":
        pack(a)
        return
    rows = collect(a)
    kept = carried(a.size, rows)
    ref = write_csv(rows, argv, a.size, kept)
    if kept:  # the figures need every run's series: they stay as they were
        print("figures not redrawn: no run data here for %s" % " ".join(kept))
        return
    plots(rows, ref, a.size)


if __name__ == "__main__":
    main()
