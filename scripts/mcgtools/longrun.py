"""Long hopper runs in checkpointed stretches: a run that is stopped at any moment goes on
from its last checkpoint when the driver is started again.

A run lives in a folder of its own (`out`): restart/ holds the example's checkpoints
(<name>.<step>.restart, written every `ckpt` s of discharge by the example's `-var ckpt`),
discharge.txt and levels.txt the records, and segments.csv one row per stretch (steps, wall
and loop time, ranks, revision, machine). Several variants can share one fill: the fill is a
run of its own with `-var fillonly 1`, whose restart/open.restart every variant starts from.

    from mcgtools import longrun
    longrun.fill(example_dir, fill_dir, script, vars, np_)
    longrun.advance(example_dir, run_dir, script, vars, np_, start=open_restart, tend=1.0)

Runs that must all use one binary while the checkout moves on set LIGGGHTS_BIN to a copy of it
and MCG_BIN_REVISION to the revision it was built at (recorded in segments.csv).
"""
import csv
import glob
import os
import re
import subprocess
import time

from .mpi import mpi_launcher
from .revision import git_revision, machine

def _revision():
    """the revision the binary was built at: MCG_BIN_REVISION when the runs use a binary kept
    aside (LIGGGHTS_BIN), else this checkout's"""
    return os.environ.get("MCG_BIN_REVISION") or git_revision(_root())


SEGMENT_FIELDS = ["segment", "from_step", "to_step", "steps", "ranks", "wall_s", "loop_s", "cpu_s",
                  "revision", "machine"]


def checkpoints(run_dir):
    """(step, path) of the run's checkpoints, oldest first"""
    out = []
    for p in glob.glob(os.path.join(run_dir, "restart", "*.restart")):
        m = re.search(r"\.(\d+)\.restart$", p)
        if m:
            out.append((int(m.group(1)), p))
    return sorted(out)


def _loop_times(log):
    """(loop seconds, steps) of each run of a LIGGGHTS log"""
    res = []
    if os.path.exists(log):
        for line in open(log, errors="replace"):
            m = re.match(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", line)
            if m:
                res.append((float(m.group(1)), int(m.group(3))))
    return res


def truncate_records(run_dir, t_keep):
    """drop the record rows written after simulated time t_keep (those of a stretch that was
    stopped after its last checkpoint; the next stretch writes them again)"""
    for name in ("discharge.txt", "levels.txt"):
        p = os.path.join(run_dir, name)
        if not os.path.exists(p):
            continue
        keep = []
        for line in open(p):
            s = line.split()
            if s and not line.startswith("#"):
                try:
                    if float(s[0]) > t_keep + 1e-12:
                        continue
                except ValueError:
                    pass
            keep.append(line)
        with open(p, "w") as f:
            f.writelines(keep)


def _launch(example_dir, script, variables, np_, log, stdout, nice):
    cmd = ["stdbuf", "-oL", os.environ.get("LIGGGHTS_BIN", os.path.join(_root(), "build", "liggghts")),
           "-in", script, "-log", log, "-echo", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    cmd = mpi_launcher(np_) + cmd
    if nice:
        cmd = ["nice", "-n", str(nice)] + cmd
    t0 = time.time()
    with open(stdout, "w") as f:
        rc = subprocess.call(cmd, cwd=example_dir, stdout=f, stderr=subprocess.STDOUT)
    return rc, time.time() - t0


def _root():
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _record_segment(run_dir, row):
    p = os.path.join(run_dir, "segments.csv")
    new = not os.path.exists(p)
    with open(p, "a", newline="") as f:
        w = csv.DictWriter(f, SEGMENT_FIELDS)
        if new:
            w.writeheader()
        w.writerow(row)


def fill(example_dir, fill_dir, script, variables, np_, nice=0):
    """fill and settle once (-var fillonly 1); returns the opening restart file. With
    variables["ckpt"] > 0 the fill writes restart/fill.<step>.restart on the way, and a fill
    that was stopped goes on from the last of them (-var fillcont 1)"""
    opened = os.path.join(fill_dir, "restart", "open.restart")
    if os.path.exists(opened):
        return opened
    os.makedirs(fill_dir, exist_ok=True)
    var = dict(variables, out=fill_dir, fillonly=1)
    cks = [(s, p) for s, p in checkpoints(fill_dir) if os.path.basename(p).startswith("fill.")]
    step = 0
    if cks:
        step, restart = cks[-1]
        var.update(fillcont=1, restartfile=restart)
        for _, p in cks[:-1]:  # one checkpoint is enough to go on from
            os.remove(p)
    seg = len(glob.glob(os.path.join(fill_dir, "log.fill*.liggghts"))) + 1
    tag = "fill" if seg == 1 else "fill.%d" % seg
    log = os.path.join(fill_dir, "log.%s.liggghts" % tag)
    rc, wall = _launch(example_dir, script, var, np_, log, os.path.join(fill_dir, "stdout.%s.txt" % tag), nice)
    loops = _loop_times(log)
    done = sum(s for _, s in loops)
    _record_segment(fill_dir, dict(segment="fill", from_step=step, to_step=step + done, steps=done, ranks=np_,
                                   wall_s="%.1f" % wall, loop_s="%.1f" % sum(t for t, _ in loops),
                                   cpu_s="%.1f" % (np_ * sum(t for t, _ in loops)),
                                   revision=_revision(), machine=machine()))
    if rc != 0 or not os.path.exists(opened):
        raise RuntimeError("fill in %s stopped (rc %d): see %s there; started again, it goes on from its last "
                           "checkpoint" % (fill_dir, rc, os.path.basename(log).replace("log.", "stdout.")
                                           .replace(".liggghts", ".txt")))
    return opened


def advance(example_dir, run_dir, script, variables, np_, start, nopen, dt, tend, nice=0):
    """run one stretch: from the run's last checkpoint (or `start`, the opening restart, for a
    new run) up to tend s of discharge, the example writing checkpoints on the way. Returns the
    discharge time reached (from the records)."""
    os.makedirs(os.path.join(run_dir, "restart"), exist_ok=True)
    cks = checkpoints(run_dir)
    if cks:
        step, restart = cks[-1]
        truncate_records(run_dir, (step - nopen) * dt)
    else:
        step, restart = nopen, start
        for name in ("discharge.txt", "levels.txt"):  # a stretch stopped before its first checkpoint
            if os.path.exists(os.path.join(run_dir, name)):
                os.remove(os.path.join(run_dir, name))
    nend = nopen + int(round(tend / dt))
    if step >= nend:
        return (step - nopen) * dt
    seg = len([p for p in glob.glob(os.path.join(run_dir, "log.*.liggghts"))]) + 1
    log = os.path.join(run_dir, "log.%d.liggghts" % seg)
    var = dict(variables, out=run_dir, cont=1, restartfile=restart, tend=tend)
    rc, wall = _launch(example_dir, script, var, np_, log, os.path.join(run_dir, "stdout.%d.txt" % seg), nice)
    loops = _loop_times(log)
    done = sum(s for _, s in loops)
    _record_segment(run_dir, dict(segment=seg, from_step=step, to_step=step + done, steps=done, ranks=np_,
                                  wall_s="%.1f" % wall, loop_s="%.1f" % sum(t for t, _ in loops),
                                  cpu_s="%.1f" % (np_ * sum(t for t, _ in loops)),
                                  revision=_revision(), machine=machine()))
    if rc != 0:
        raise RuntimeError("stretch %d in %s stopped (rc %d): see stdout.%d.txt there" % (seg, run_dir, rc, seg))
    return (step + done - nopen) * dt


def summary(fill_dir, run_dir):
    """what the stretches of a run (its fill's and its own segments.csv) cost and ran on:
    fill and discharge CPU seconds, discharge steps, wall seconds, revisions, machines"""
    segs = []
    for d in (fill_dir, run_dir):
        p = os.path.join(d, "segments.csv")
        if os.path.exists(p):
            with open(p) as f:
                segs += list(csv.DictReader(f))
    dis = [s for s in segs if s["segment"] != "fill"]
    return dict(fill_cpu_s=sum(float(s["cpu_s"]) for s in segs if s["segment"] == "fill"),
                discharge_cpu_s=sum(float(s["cpu_s"]) for s in dis),
                discharge_steps=sum(int(s["steps"]) for s in dis),
                wall_s=sum(float(s["wall_s"] or 0.0) for s in segs),
                revisions="/".join(sorted(set(s["revision"] for s in segs))),
                machine="/".join(sorted(set(s["machine"] for s in segs))))


def opening_primaries(fill_dir):
    """the primary particles the fill held at the opening (the 'MCG opening with N primary
    particles' line of its last stretch), or None"""
    for p in sorted(glob.glob(os.path.join(fill_dir, "stdout.fill*.txt"))):
        for line in open(p, errors="replace"):
            m = re.match(r"MCG opening with ([0-9.eE+]+) primary particles", line)
            if m:
                return int(float(m.group(1)))
    return None
