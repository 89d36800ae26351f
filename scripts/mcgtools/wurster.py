"""Read back a Wurster coater run (scripts/run_wurster.py): residence time in the spray zone per
primary particle, circulating mass flow up the tube, entity counts, time shares.

  scripts/wurster_post.py CASE_DIR [--tw0 T0 --tw1 T1]        prints one JSON line

- Residence times per primary: each entity of the res.<step>.dump written at the window's end
  stands for l^3 primaries; its record (mean, mean square of their times) is rebuilt as two
  halves at mean -+ sd (src-plugin/physics/residence.h: exact after one merge of two equal
  grains, mean and variance exact always). The mean residence time is the mean over primaries.
- Circulating mass flow: least-squares slope of the mass counted upward through the disk in
  the tube against time over the window [tw0, tw1] (fluid time), with the scatter of the
  slopes of five equal blocks as its uncertainty.
Stdlib only.
"""
import argparse
import glob
import json
import math
import os
import re

from .stats import block_slope
from .tables import read_dump, read_table  # noqa: F401  (read_dump: for the ladder)


def series(case):
    return read_table(os.path.join(case, "wurster.txt"))


def residence_samples(case):
    """(times, weights) per primary: two points per entity, l^3 / 2 primaries each"""
    dumps = sorted(glob.glob(os.path.join(case, "res.*.dump")), key=lambda p: int(re.findall(r"(\d+)", p)[-1]))
    if not dumps:
        return None, None
    cols, rows = read_dump(dumps[-1])
    il, im, i2 = cols.index("f_cgFactor"), cols.index("f_mcgRes_res[1]"), cols.index("f_mcgRes_res[2]")
    ts, ws = [], []
    for r in rows:
        w = r[il] ** 3
        m, s = r[im], math.sqrt(max(r[i2] - r[im] ** 2, 0.0))
        lo, hi = m - s, m + s
        if lo < 0:
            hi, lo = hi + lo, 0.0
        ts += [lo, hi]
        ws += [0.5 * w, 0.5 * w]
    return ts, ws


def solver_cpu(log, clock="ExecutionTime"):
    """CPU time of the solver process (OpenFOAM's ExecutionTime; with clock="ClockTime" its wall
    time), summed over the segments of a run that was continued (each restarts the clock). A
    segment stopped after its last checkpoint counts only up to the time the next segment
    restarted from, so that the steps done twice count once. Unlike wall time, CPU time does not
    grow when other jobs share the machine."""
    pat = re.compile(r".*%s = ([\d.e+-]+) s" % clock)
    segs, t_now = [], None
    for line in open(log, errors="replace"):
        m = re.match(r"Time = ([\d.e+-]+)\s*$", line)
        if m:
            t_now = float(m.group(1))
            continue
        m = pat.match(line)
        if m:
            e = float(m.group(1))
            if not segs or e < segs[-1][-1][1]:
                segs.append([])
            segs[-1].append((t_now, e))
    cpu = 0.0
    for k, seg in enumerate(segs):
        nxt = segs[k + 1][0][0] if k + 1 < len(segs) else None
        if nxt is None:
            cpu += seg[-1][1]
        else:  # the next segment's first step is its restart time + dt
            kept = [e for t, e in seg if t is not None and t < nxt - 1e-12]
            cpu += kept[-1] if kept else 0.0
    return cpu


def time_shares(case):
    log = os.path.join(case, "log.mcgDEMFoam")
    if not os.path.exists(log):
        return {}
    last = [l for l in open(log, errors="replace") if "time shares" in l]
    if not last:
        return {}
    m = re.search(r"DEM ([\d.e+-]+)%, CFD ([\d.e+-]+)%, coupling ([\d.e+-]+)% of ([\d.e+-]+) s; (\d+) couplings", last[-1])
    out = dict(dem=float(m.group(1)) / 100, cfd=float(m.group(2)) / 100, coupling=float(m.group(3)) / 100,
               total_s=float(m.group(4)), couplings=int(m.group(5)))
    out["cpu_s"] = solver_cpu(log)
    return out


def analyse(case, tw0, tw1):
    rows = series(case)
    win = [r for r in rows if tw0 - 1e-9 <= r[0] <= tw1 + 1e-9]
    out = dict(case=case, t_end=rows[-1][0] if rows else 0.0)
    if len(win) >= 10:
        ts, ms = [r[0] for r in win], [r[1] for r in win]
        out["circulation_kg_s"], out["circulation_err"] = block_slope(ts, ms, 5)
        out["entities_mean"] = sum(r[2] for r in win) / len(win)
        out["primaries"] = win[-1][3]
        out["mean_residence_fix_s"] = win[-1][4]
    c2 = os.path.join(case, "count2.txt")
    if os.path.exists(c2):  # a second counting disk (make_wurster.py --count-height2)
        w2 = [r for r in read_table(c2) if tw0 - 1e-9 <= r[0] <= tw1 + 1e-9]
        if len(w2) >= 10:
            t2 = [r[0] for r in w2]
            for key, col in (("circulation2", 1), ("down1", 2), ("down2", 3)):
                if all(len(r) > col for r in w2):
                    out[key + "_kg_s"], out[key + "_err"] = block_slope(t2, [r[col] for r in w2], 5)
    ts, ws = residence_samples(case)
    if ts is not None and out.get("t_end", 0) >= tw1 - 1e-6:
        W = sum(ws)
        out["mean_residence_s"] = sum(t * w for t, w in zip(ts, ws)) / W
        out["fraction_zero"] = sum(w for t, w in zip(ts, ws) if t <= 0) / W
        hist = [0.0] * 40
        for t, w in zip(ts, ws):
            if t > 0:
                hist[min(int(t / 0.002), 39)] += w / W
        out["rtd_bin_s"] = 0.002
        out["rtd"] = hist
    out.update(time_shares(case))
    return out


def main(argv=None):
    """the command line of scripts/wurster_post.py"""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case")
    p.add_argument("--tw0", type=float, default=0.3)
    p.add_argument("--tw1", type=float, default=0.8)
    a = p.parse_args(argv)
    print(json.dumps(analyse(a.case, a.tw0, a.tw1)))
