#!/usr/bin/env python3
"""Conical hopper at the paper's size (Table 3: 40 mm cylinder, 25 mm orifice tube, filled to
the top of the 67.2 mm cone), MCG 8/4/2 at both zone placements and MCG 16/8/4, in
checkpointed stretches.

  validation/conical_hopper/run_paper.py [--np 2] [--tend 1.0] [--only NAME ...] [--nice 10]
  validation/conical_hopper/run_paper.py --reference   (the CG l = 2 bed for the cost protocol)
  validation/conical_hopper/run_paper.py --collect
  validation/conical_hopper/run_paper.py --small --tend 0.1 --np 1   (the reduced size, for cost_small.json)

Each variant runs in paper_runs/<name>/ (not committed: restart files); 8/4/2 (1) and (2) share
one fill at l = 8 (paper_runs/fill_l8/), 16/8/4 has its own at l = 16. Started again, the
driver goes on from each run's last checkpoint (every --ckpt s of discharge), so a run that was
stopped loses at most one checkpoint interval. --collect writes paper.csv (rates over the
discharged time so far, entities per level, CPU time of the stretches) and paper_discharge.csv
(the records, every 0.01 s). dt is 4e-6 s (as the reduced size, whose CG l = 2 reference is
what the rates are held against; the paper's 2e-6 s halves the step).
"""
import argparse
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from mcgtools import longrun
    from mcgtools.revision import git_revision, machine
    from mcgtools.stats import discharge_rate
    from mcgtools.tables import read_table
except ImportError:
    sys.exit("run_paper.py: run it with .venv/bin/python (scripts/setup makes it) or with PYTHONPATH=scripts")

ROOT = os.path.dirname(os.path.dirname(HERE))
EXAMPLE = os.path.join(ROOT, "examples", "conical_hopper")
RUNS = os.path.join(HERE, "paper_runs")
DT = 4e-6
TFILL = 0.3
NOPEN = int(round(TFILL / DT))
REF_REDUCED = 3.69e-3   # kg/s, CG l = 2 at the reduced size (results.csv, row cg2)
REF_PAPER = 3.66e-3     # kg/s, the paper's CG l = 2 (Table 4)

# name: (label, fill factor, z1, z2, paper's delta, paper's t_n)
VARIANTS = {
    "mcg842": ("MCG 8/4/2 (1)", 8, 0.03, 0.015, -0.005, 0.040),
    "mcg842b": ("MCG 8/4/2 (2)", 8, 0.025, 0.01, -0.005, 0.022),
    "mcg1684": ("MCG 16/8/4", 16, 0.025, 0.01, -0.208, 0.004),
}
COMMON = dict(size="paper", mode="mcg", dt=DT, tfill=TFILL)
# the reference CG l = 2 at the paper's size (about 1.06e6 grains), for the cost protocol only:
# built on a lattice, settled for 0.01 s and discharged for 0.01 s (a poured fill would take
# 0.3 s of 1.06e6 grains)
REF_TFILL = 0.01
REF_FLOW = 0.01
REF_VARS = dict(size="paper", mode="cg", l=2, dt=DT, tfill=REF_TFILL, fill="lattice")


def run(args):
    if args.reference_small:
        # the reduced size's CG l = 2 (poured, as the ladder's reference) to 0.1 s of discharge:
        # its cost per grain and step in a flowing state, for the paper-size estimate
        d = os.path.join(RUNS, "cg2_small_fill")
        var = dict(size="small", mode="cg", l=2, dt=DT, tfill=0.2)
        opened = longrun.fill(EXAMPLE, d, "in.conical_hopper", var, args.np, args.nice)
        t = longrun.advance(EXAMPLE, os.path.join(RUNS, "cg2_small"), "in.conical_hopper", dict(var, ckpt=0.05),
                            args.np, opened, int(round(0.2 / DT)), DT, 0.1, args.nice)
        print("cg2 small: discharged for %.3f s" % t, flush=True)
        return
    if args.reference:
        d = os.path.join(RUNS, "cg2_lattice")
        print("cg2: lattice bed at l = 2 in %s" % os.path.relpath(d, ROOT), flush=True)
        opened = longrun.fill(EXAMPLE, d, "in.conical_hopper", REF_VARS, args.np, args.nice)
        # then REF_FLOW s of discharge, so that the timed window sees the orifice flowing (the
        # neighbour builds of a flowing bed; the settled lattice alone is cheaper per step)
        run_dir = os.path.join(RUNS, "cg2_flow")
        t = longrun.advance(EXAMPLE, run_dir, "in.conical_hopper", dict(REF_VARS, ckpt=REF_FLOW), args.np, opened,
                            int(round(REF_TFILL / DT)), DT, REF_FLOW, args.nice)
        print("cg2: discharged for %.3f s" % t, flush=True)
        return
    size = "small" if args.small else "paper"
    pre = "small_" if args.small else ""
    for name in args.only or list(VARIANTS):
        label, l, z1, z2, _, _ = VARIANTS[name]
        fill_dir = os.path.join(RUNS, "%sfill_l%d" % (pre, l))
        print("%s: fill at l = %d in %s" % (name, l, os.path.relpath(fill_dir, ROOT)), flush=True)
        opened = longrun.fill(EXAMPLE, fill_dir, "in.conical_hopper", dict(COMMON, l=l, size=size), args.np, args.nice)
        run_dir = os.path.join(RUNS, pre + name)
        var = dict(COMMON, l=l, z1=z1, z2=z2, ckpt=args.ckpt, size=size)
        t = longrun.advance(EXAMPLE, run_dir, "in.conical_hopper", var, args.np, opened, NOPEN, DT, args.tend,
                            args.nice)
        print("%s: discharged for %.3f s" % (name, t), flush=True)


def collect(args):
    rows = []
    series = {}
    for name, (label, l, z1, z2, pdelta, ptn) in VARIANTS.items():
        d = os.path.join(RUNS, name, "discharge.txt")
        if not os.path.exists(d):
            continue
        rec = read_table(d)
        t_end = rec[-1][0]
        t0 = min(0.1, t_end / 3)
        try:
            r, se, t0, t1 = discharge_rate(rec, t0, None, 5)
        except ValueError:
            continue
        seg = longrun.summary(os.path.join(RUNS, "fill_l%d" % l), os.path.join(RUNS, name))
        dis_cpu, dis_steps = seg["discharge_cpu_s"], seg["discharge_steps"]
        lev = os.path.join(RUNS, name, "levels.txt")
        levels = ""
        if os.path.exists(lev):
            last = read_table(lev)[-1]
            levels = " ".join("l%g:%d" % (last[k], last[k + 1]) for k in range(1, len(last) - 1, 2) if last[k + 1] > 0)
        ent = [x[2] for x in rec if x[0] >= t0]
        rows.append(dict(variant=name, label=label, t_discharged_s="%.3f" % t_end, window_s="%.3f-%.3f" % (t0, t1),
                         rate_kg_s="%.5g" % r, stderr_kg_s="%.2g" % se,
                         delta_vs_reduced_cg2="%+.4f" % ((r - REF_REDUCED) / REF_REDUCED),
                         delta_vs_paper_cg2="%+.4f" % ((r - REF_PAPER) / REF_PAPER), paper_delta=pdelta,
                         entities_mean="%.0f" % (sum(ent) / len(ent)), levels_at_end=levels,
                         fill_cpu_s="%.0f" % seg["fill_cpu_s"], discharge_cpu_s="%.0f" % dis_cpu,
                         discharge_steps=dis_steps, wall_s="%.0f" % seg["wall_s"],
                         cpu_s_per_sim_s="%.0f" % (dis_cpu / (dis_steps * DT)) if dis_steps else "",
                         paper_t_norm=ptn, revisions=seg["revisions"], machine=seg["machine"]))
        series[name] = rec
    if not rows:
        sys.exit("no paper-size run has records yet")
    out = os.path.join(HERE, "paper.csv")
    with open(out, "w", newline="") as f:
        f.write("# command: validation/conical_hopper/run_paper.py --collect (runs: run_paper.py --np 2 --tend 1.0)\n")
        f.write("# size paper, dt %g s, fill %.1f s; rates (least squares, 5-block stderr) against the reduced CG l = 2 "
                "(%.4g kg/s) and the paper's (%.4g kg/s); cpu = ranks x loop time, wall = wall time, of the stretches "
                "that ended by themselves (a stretch stopped by hand is not in them; the runs' cost, not the cost "
                "protocol's: see validation/README.md)\n" % (DT, TFILL, REF_REDUCED, REF_PAPER))
        w = csv.DictWriter(f, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    out2 = os.path.join(HERE, "paper_discharge.csv")
    with open(out2, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant", "time_since_opening_s", "mass_through_outlet_kg", "entities"])
        for name, rec in series.items():
            for x in rec:
                if abs(x[0] / 0.01 - round(x[0] / 0.01)) < 1e-6:
                    w.writerow([name, "%.3f" % x[0], "%.6g" % x[1], int(x[2])])
    print("wrote %s and %s" % (os.path.relpath(out, ROOT), os.path.relpath(out2, ROOT)))
    for r in rows:
        print("%-8s %s s  rate %s +- %s  delta %s (paper %s)  entities %s" % (
            r["variant"], r["t_discharged_s"], r["rate_kg_s"], r["stderr_kg_s"], r["delta_vs_reduced_cg2"],
            r["paper_delta"], r["entities_mean"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--tend", type=float, default=1.0, help="discharge time to reach [s]")
    ap.add_argument("--ckpt", type=float, default=0.05, help="checkpoint interval [s of discharge]")
    ap.add_argument("--only", nargs="*", choices=list(VARIANTS))
    ap.add_argument("--nice", type=int, default=0, help="run the stretches at this niceness")
    ap.add_argument("--collect", action="store_true")
    ap.add_argument("--small", action="store_true",
                    help="the same variants at the reduced size (paper_runs/small_<name>/): their checkpoints "
                         "time the reduced size by the cost protocol (cost_small.json)")
    ap.add_argument("--reference-small", action="store_true",
                    help="run the reduced size's CG l = 2 to 0.1 s of discharge (cost per grain-step in flow)")
    ap.add_argument("--reference", action="store_true",
                    help="build the CG l = 2 bed at the paper's size on a lattice (for the cost protocol)")
    a = ap.parse_args()
    collect(a) if a.collect else run(a)


if __name__ == "__main__":
    main()
