#!/usr/bin/env python3
"""The children's spin at birth, compared on both hoppers (spin_at_birth.csv).

  validation/spin_at_birth.py --run [--hopper rectangular|conical] [--seeds N] [--rules R ...] [--bin B]
                                   (the runs: rectangular 3 rules x 3 seeds, conical 3 x 2)
  validation/spin_at_birth.py                   (collects them into spin_at_birth.csv)

Three rules, each at the examples' defaults otherwise (MCG 4/2/1 at the paper's zone heights,
MCG 8/4/2 at placement (1)):
  default  the paper's spin once grown (w l_parent / l_child), I w kept while growing: a child is
           born (r_reg / r_start)^2 = 13.9 x faster than that (fix mcg/refine spin paper,
           fix mcg/factor growth_spin keep);
  paper    the paper's own: born at w l_parent / l_child and kept at that while growing
           (growth_spin omega): growth then makes angular momentum and rotational energy;
  rigid    the children move as the parent's rigid body (spin rigid): its angular momentum kept,
           no child surface faster than the parent's, growth keeping I w.
Per rule: the discharge rate (mean over the seeds, its standard error), its deviation from the
hopper's reference row in its results.csv (rectangular: no CG; conical: CG l = 2), and the
level-change audit of fix mcg/factor per refinement (the run-end line: change of angular momentum,
of translational and rotational kinetic energy at birth, and what growth then did to the
growers' rotational energy), and the share of the mass through the outlet that left still
shrunk over the whole discharge (its opening included), averaged over the seeds; delta_late:
the deviation over the window's last part only (from LATE), past the opening's transient. The runs live in the hoppers' runs/
folders as their ladders' rungs (run_ladder.py names them mcg421_rate03_every30,
mcg421_spin_paper, mcg421_spin_rigid; mcg842_spin_default, _paper, _rigid).
"""
import argparse
import csv
import importlib.util
import os
import re
import sys
import types

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from mcgtools import hopper_ladder as L
    from mcgtools.stats import discharge_rate
    from mcgtools.tables import read_table
except ImportError:
    sys.exit("spin_at_birth.py: run it with .venv/bin/python (scripts/setup makes it) or with PYTHONPATH=scripts")

RULES = [("default", "mcg421_rate03_every30", "mcg842_spin_default"),
         ("paper", "mcg421_spin_paper", "mcg842_spin_paper"),
         ("rigid", "mcg421_spin_rigid", "mcg842_spin_rigid")]
OUT = os.path.join(HERE, "spin_at_birth.csv")
LATE = {"rectangular_hopper": 0.2, "conical_hopper": 0.17}  # start of delta_late's window [s after the opening]
NUM = r"([-+0-9.eE]+)"


def ladder(case):
    spec = importlib.util.spec_from_file_location(case + "_ladder", os.path.join(HERE, case, "run_ladder.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.CASE


def variant(case, name):
    return next(v for v in case.variants if v.name == name)


def audit(log):
    """(refinements, |change of L|, change of KE translational, rotational, growth's change of the
    growers' rotational energy) from the last run-end lines of fix mcg/factor in a log"""
    text = open(log, errors="replace").read()
    ref = re.findall(r"(\d+) refinements so far changed mass by \S+ kg, momentum by \S+ kg m/s, angular momentum by "
                     + NUM + r" kg m\^2/s .*?kinetic energy by " + NUM + " J translational and " + NUM + " J rotational",
                     text)
    grow = re.findall(r"growth so far changed the growers' rotational energy by " + NUM + " J", text)
    if not ref:
        return None
    n, dl, kt, kr = ref[-1]
    return int(n), float(dl), float(kt), float(kr), float(grow[-1]) if grow else 0.0


def outlet_shrunk_share(log):
    """the share of the mass through the outlet that left still shrunk, over the discharge run
    (fix mcg/factor's last run-end line; None before the fix reported it)"""
    m = re.findall(r"the outlets deleted \S+ kg so far, " + NUM + "% of it", open(log, errors="replace").read())
    return float(m[-1]) / 100.0 if m else None


def reference_rate(case_dir):
    """the rate and its standard error of the first row (the reference) of a hopper's results.csv"""
    with open(os.path.join(HERE, case_dir, "results.csv")) as f:
        rows = list(csv.reader(l for l in f if not l.startswith("#")))
    return rows[1][0], float(rows[1][1]), float(rows[1][2])


def run(args):
    for case_dir, col in (("rectangular_hopper", 1), ("conical_hopper", 2)):
        if args.hopper and not case_dir.startswith(args.hopper):
            continue
        case = ladder(case_dir)
        for rule in RULES:
            if args.rules and rule[0] not in args.rules:
                continue
            v = variant(case, rule[col])
            a = types.SimpleNamespace(bin=args.bin, np=1, tend=case.tend, var=[], seeds=args.seeds,
                                      progress_tag="spin %s, %s" % (rule[0], case_dir))
            L.run_one(case, v, a)


def committed_rows():
    """the rows spin_at_birth.csv holds now, by (hopper, rule): a rule whose runs are not here
    (another machine made them) keeps its committed row"""
    if not os.path.exists(OUT):
        return {}
    with open(OUT) as f:
        return dict(((r["hopper"], r["rule"]), r) for r in csv.DictReader(l for l in f if not l.startswith("#")))


def collect(args):
    rows = []
    before = committed_rows()
    for case_dir, col in (("rectangular_hopper", 1), ("conical_hopper", 2)):
        case = ladder(case_dir)
        ref_label, ref_rate, ref_se = reference_rate(case_dir)
        for rule in RULES:
            v = variant(case, rule[col])
            runs = [n for n, _ in L.seed_runs(v) if os.path.exists(os.path.join(case.here, "runs", n, "wall_s"))]
            if not runs:
                kept = before.get((case_dir.replace("_hopper", ""), rule[0]))
                print("%s %s: no finished run here%s" % (case_dir, rule[0], ", its committed row kept" if kept else ""))
                if kept:
                    rows.append(kept)
                continue
            got = [L.collect_run(case, v, os.path.join(case.here, "runs", n), types.SimpleNamespace(t0=case.t0))
                   for n in runs]
            rates = [g["rate"] for g in got]
            k = len(rates)
            mean = sum(rates) / k
            se = (sum((r - mean) ** 2 for r in rates) / (k - 1) / k) ** 0.5 if k > 1 else got[0]["se"]
            au = [audit(os.path.join(case.here, "runs", n, "log.liggghts")) for n in runs]
            au = [x for x in au if x]
            per = [sum(x[i] / x[0] for x in au) / len(au) for i in range(1, 5)] if au else [float("nan")] * 4
            shares = [outlet_shrunk_share(os.path.join(case.here, "runs", n, "log.liggghts")) for n in runs]
            shares = [x for x in shares if x is not None]
            # the last third of the window (the rate rises through it after the opening)
            late = [discharge_rate(read_table(os.path.join(case.here, "runs", n, "discharge.txt")), LATE[case_dir],
                                   None, 3)[0] for n in runs]
            rows.append(dict(hopper=case_dir.replace("_hopper", ""), rule=rule[0], variant=v.name, seeds=k,
                             rate_kg_s="%.6g" % mean, rate_stderr_kg_s="%.2g" % se, reference=ref_label,
                             delta="%.4f" % (mean / ref_rate - 1.0),
                             delta_stderr="%.4f" % ((mean / ref_rate) * ((se / mean) ** 2 + (ref_se / ref_rate) ** 2) ** 0.5),
                             refinements="%.0f" % (sum(x[0] for x in au) / max(len(au), 1)),
                             dL_per_refinement="%.3g" % per[0], dKE_trans_per_refinement_J="%.3g" % per[1],
                             dKE_rot_per_refinement_J="%.3g" % per[2], growth_dKE_rot_per_refinement_J="%.3g" % per[3],
                             delta_late="%.4f" % (sum(late) / len(late) / ref_rate - 1.0),
                             outlet_shrunk_share="%.4f" % (sum(shares) / len(shares)) if shares else "",
                             revisions="/".join(sorted(set(g["revision"] for g in got)))))
    with open(OUT, "w", newline="") as f:
        f.write("# command: validation/spin_at_birth.py --run; validation/spin_at_birth.py\n")
        f.write("# one run per seed after another on 1 core of a 2-core machine beside other jobs (no timing here)\n")
        fields = []
        for r in rows:  # a kept row may lack the newer columns
            fields += [k for k in r if k not in fields]
        w = csv.DictWriter(f, fields, restval="")
        w.writeheader()
        w.writerows(rows)
    print("wrote %s (%d rows)" % (os.path.relpath(OUT), len(rows)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", action="store_true", help="run what has not finished, then collect")
    ap.add_argument("--hopper", choices=("rectangular", "conical"), help="--run: only this hopper's runs")
    ap.add_argument("--seeds", type=int, metavar="N", help="--run: only the first N seeds of each rule")
    ap.add_argument("--rules", nargs="*", choices=[r[0] for r in RULES], help="--run: only these rules")
    root = os.path.dirname(HERE)
    ap.add_argument("--bin", default=os.environ.get("LIGGGHTS_BIN", os.path.join(root, "build", "liggghts")))
    args = ap.parse_args()
    if args.run:
        run(args)
    collect(args)


if __name__ == "__main__":
    main()
