#!/usr/bin/env python3
"""Rectangular hopper in the paper's box (Table 1: 40 mm wide and 40 mm deep, walls with
friction, 0.16 m of fill, 10 mm slot), in checkpointed stretches.

  validation/rectangular_hopper/run_paper.py [--np 2] [--tend 0.5] [--only mcg421 nocg] [--nice 10]
  validation/rectangular_hopper/run_paper.py --reference   (the no-CG lattice bed, for the cost protocol)
  validation/rectangular_hopper/run_paper.py --collect
  validation/rectangular_hopper/run_paper.py --small --tend 0.1 --np 1   (the reduced slab, for cost_small.json)

mcg421: MCG 4/2/1 with the example's defaults and the paper's zone heights (0.02 / 0.01 m),
poured at l = 4. nocg: no CG, poured (about 240,000 grains; hours on 2 cores: run it in
stretches, it goes on from its last checkpoint). --reference builds the no-CG bed on a lattice
(-var fill lattice), settles it for 0.01 s and discharges it for 0.01 s: the cost protocol's
reference window (cost_paper.json), an upper bound as the conical hopper's. Runs live in
paper_runs/<name>/ (not committed: restart files); --collect writes paper.csv. --small runs the
same variants at the reduced size (the 16 mm periodic slab, 60 mm fill; paper_runs/small_<name>/)
with checkpoints every 0.05 s of discharge: the cost protocol times them (cost_small.json).
"""
import argparse
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from mcgtools import longrun
    from mcgtools.stats import discharge_rate
    from mcgtools.tables import read_table, read_variants
except ImportError:
    sys.exit("run_paper.py: run it with .venv/bin/python (scripts/setup makes it) or with PYTHONPATH=scripts")

ROOT = os.path.dirname(os.path.dirname(HERE))
EXAMPLE = os.path.join(ROOT, "examples", "rectangular_hopper")
RUNS = os.path.join(HERE, "paper_runs")
DT_FINE = 3.2e-6
TFILL = 0.25
PAPER_RATE = 0.17  # kg/s, the paper's no CG (Table 2)

# name: (label, -var settings, the finest factor)
VARIANTS = {
    "mcg421": ("MCG 4/2/1", dict(mode="mcg", l=4, z1=0.02, z2=0.01), 1),
    "nocg": ("no CG", dict(mode="nocg", l=1), 1),
}
REF_TFILL = 0.01
REF_FLOW = 0.01


def run(args):
    if args.reference:
        var = dict(size="paper", mode="nocg", l=1, fill="lattice", tfill=REF_TFILL)
        opened = longrun.fill(EXAMPLE, os.path.join(RUNS, "nocg_lattice"), "in.rectangular_hopper", var, args.np,
                              args.nice)
        t = longrun.advance(EXAMPLE, os.path.join(RUNS, "nocg_flow"), "in.rectangular_hopper",
                            dict(var, ckpt=REF_FLOW), args.np, opened, int(round(REF_TFILL / DT_FINE)), DT_FINE,
                            REF_FLOW, args.nice)
        print("nocg lattice: discharged for %.3f s" % t, flush=True)
        return
    size, pre = ("small", "small_") if args.small else ("paper", "")
    for name in args.only or list(VARIANTS):
        label, var, lmin = VARIANTS[name]
        var = dict(var, size=size, tfill=TFILL)
        dt = DT_FINE * lmin
        name = pre + name
        fill_dir = os.path.join(RUNS, "fill_" + name)
        print("%s: fill in %s" % (name, os.path.relpath(fill_dir, ROOT)), flush=True)
        opened = longrun.fill(EXAMPLE, fill_dir, "in.rectangular_hopper", dict(var, ckpt=args.ckpt), args.np,
                              args.nice)
        t = longrun.advance(EXAMPLE, os.path.join(RUNS, name), "in.rectangular_hopper", dict(var, ckpt=args.ckpt),
                            args.np, opened, int(round(TFILL / dt)), dt, args.tend, args.nice)
        print("%s: discharged for %.3f s" % (name, t), flush=True)


def collect(args):
    rows = []
    before = read_variants(os.path.join(HERE, "paper.csv"))  # as committed
    for name, (label, var, lmin) in VARIANTS.items():
        d = os.path.join(RUNS, name, "discharge.txt")
        if not os.path.exists(d):
            continue
        rec = read_table(d)
        t_end = rec[-1][0]
        try:
            r, se, t0, t1 = discharge_rate(rec, min(0.1, t_end / 3), None, 5)
        except ValueError:
            continue
        seg = longrun.summary(os.path.join(RUNS, "fill_" + name), os.path.join(RUNS, name))
        ent = [x[2] for x in rec if x[0] >= t0]
        kept = before.get(name)
        if kept and float(kept["t_discharged_s"]) > t_end + 1e-9:
            # the committed row came from a longer run than the one here (another machine's): it stays
            print("%s: %.3f s here, the committed row's %s s kept" % (name, t_end, kept["t_discharged_s"]))
            rows.append(kept)
            continue
        rows.append(dict(variant=name, label=label, t_discharged_s="%.3f" % t_end, window_s="%.3f-%.3f" % (t0, t1),
                         rate_kg_s="%.5g" % r, stderr_kg_s="%.2g" % se,
                         delta_vs_paper_nocg="%+.4f" % ((r - PAPER_RATE) / PAPER_RATE),
                         entities_mean="%.0f" % (sum(ent) / len(ent)),
                         primaries_at_opening=longrun.opening_primaries(os.path.join(RUNS, "fill_" + name)) or "",
                         fill_cpu_s="%.0f" % seg["fill_cpu_s"], discharge_cpu_s="%.0f" % seg["discharge_cpu_s"],
                         revisions=seg["revisions"], machine=seg["machine"]))
    if not rows:
        sys.exit("no paper-box run has records yet")
    out = os.path.join(HERE, "paper.csv")
    with open(out, "w", newline="") as f:
        f.write("# command: validation/rectangular_hopper/run_paper.py --collect (runs: run_paper.py --np 2 --tend 0.5)\n")
        f.write("# size paper (40 x 40 mm box, walls with friction, 0.16 m fill); rates (least squares, 5-block "
                "stderr) against the paper's no CG (%.3g kg/s); cpu = ranks x loop time of the stretches (the runs' "
                "cost, not the cost protocol's)\n" % PAPER_RATE)
        w = csv.DictWriter(f, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("wrote %s" % os.path.relpath(out, ROOT))
    for r in rows:
        print("%-8s %s s  rate %s +- %s  vs paper %s  entities %s" % (
            r["variant"], r["t_discharged_s"], r["rate_kg_s"], r["stderr_kg_s"], r["delta_vs_paper_nocg"],
            r["entities_mean"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--tend", type=float, default=0.5, help="discharge time to reach [s]")
    ap.add_argument("--ckpt", type=float, default=0.05, help="checkpoint interval [s of discharge]")
    ap.add_argument("--only", nargs="*", choices=list(VARIANTS))
    ap.add_argument("--nice", type=int, default=0, help="run the stretches at this niceness")
    ap.add_argument("--collect", action="store_true")
    ap.add_argument("--small", action="store_true",
                    help="the same variants at the reduced size (paper_runs/small_<name>/): their checkpoints "
                         "time the reduced size by the cost protocol (cost_small.json)")
    ap.add_argument("--reference", action="store_true", help="the no-CG lattice bed for the cost protocol")
    a = ap.parse_args()
    collect(a) if a.collect else run(a)


if __name__ == "__main__":
    main()
