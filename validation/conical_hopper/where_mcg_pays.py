#!/usr/bin/env python3
"""Where MCG pays in the conical hopper: t_n against the size of the bed.

  validation/conical_hopper/where_mcg_pays.py      (writes where_mcg_pays.png and where_mcg_pays.csv)

The rule: an MCG run costs its entities against the reference's, times its cost per entity and
step. The entities follow from the zones' share of the bed: with V_f, V_m, V_c the bed's volume
below z2, between z2 and z1 and above z1 (heights above the orifice entrance; the orifice tube
lies below it, in V_f), MCG 8/4/2 holds (V_f + V_m / 8 + V_c / 64) / V entities per CG l = 2
grain, 16/8/4 (V_f / 8 + V_m / 64 + V_c / 512) / V. The curve is that ratio for the paper's
hopper shape at cylinder diameters from 10 to 60 mm, each filled to the top of its cone (the
paper's is 40 mm), times the per-entity cost the protocol measured at the paper's size; the
points are the protocol's t_n (cost_small.csv: the reduced size against its own CG l = 2;
cost_paper.csv: the paper's size against the lattice-built CG l = 2, an upper bound) and the
paper's Table 7. The reduced size (10 mm cylinder, 35 mm fill) is not on the curve's family: its
own ratio is marked.
"""
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from mcgtools.tables import read_variants
except ImportError:
    sys.exit("where_mcg_pays.py: run it with .venv/bin/python (scripts/setup makes it) or with PYTHONPATH=scripts")
D0, ANGLE, DP2 = 0.004, 75.0, 320e-6
PAPER = {"mcg842": (0.040, "MCG 8/4/2 (1)"), "mcg842b": (0.022, "MCG 8/4/2 (2)"), "mcg1684": (0.004, "MCG 16/8/4")}
ZONES = {"mcg842": (0.030, 0.015, (1.0, 1 / 8.0, 1 / 64.0)), "mcg842b": (0.025, 0.010, (1.0, 1 / 8.0, 1 / 64.0)),
         "mcg1684": (0.025, 0.010, (1 / 8.0, 1 / 64.0, 1 / 512.0))}


def radius_at(z, R):
    """the hopper's radius at height z above the orifice entrance"""
    return min(R, 0.5 * D0 + z / math.tan(ANGLE * math.pi / 180))


def volume(z0, z1, R, n=2000):
    """bed volume between heights z0 < z1 above the orifice entrance (midpoint rule)"""
    if z1 <= z0:
        return 0.0
    h = (z1 - z0) / n
    return sum(math.pi * radius_at(z0 + (k + 0.5) * h, R) ** 2 for k in range(n)) * h


def ratio(name, D, H, Lo):
    """entities of the MCG variant per CG l = 2 grain of the same bed"""
    z1, z2, w = ZONES[name]
    R = 0.5 * D
    tube = math.pi * (0.5 * D0) ** 2 * Lo
    vf = tube + volume(0.0, min(z2, H), R)
    vm = volume(z2, min(z1, H), R)
    vc = volume(z1, H, R)
    return (w[0] * vf + w[1] * vm + w[2] * vc) / (vf + vm + vc), (vf + vm + vc)



def main():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("where_mcg_pays.py: needs matplotlib (run it with .venv/bin/python)")
    small, paper = read_variants(os.path.join(HERE, "cost_small.csv")), read_variants(os.path.join(HERE, "cost_paper.csv"))
    fig, ax = plt.subplots(figsize=(7.5, 5))
    out = []
    colours = {"mcg842": "C0", "mcg842b": "C1", "mcg1684": "C2"}
    for name, (ptn, label) in PAPER.items():
        key = name + "_multi" if name + "_multi" in paper else name  # the example's default for MCG
        pe = float(paper[key]["per_entity"]) if key in paper else 1.0
        xs, ys = [], []
        for Dmm in range(10, 61, 2):
            D = Dmm * 1e-3
            Lc = (0.5 * D - 0.5 * D0) * math.tan(ANGLE * math.pi / 180)
            r, V = ratio(name, D, Lc, 0.025)
            grains = 0.6 * V / (math.pi / 6 * DP2 ** 3)
            xs.append(grains)
            ys.append(r * pe)
            out.append(dict(variant=name, cylinder_mm=Dmm, cg2_grains="%.0f" % grains, entity_ratio="%.4g" % r,
                            rule_t_n="%.4g" % (r * pe)))
        ax.plot(xs, ys, "-", color=colours[name], label="%s: rule (entities x %.2f per entity)" % (label, pe))
        r_small, V_small = ratio(name, 0.010, 0.035, 0.010)
        g_small = 0.6 * V_small / (math.pi / 6 * DP2 ** 3)
        ax.plot([g_small], [r_small * pe], "x", color=colours[name])
        for rows, marker in ((small, "o"), (paper, "s")):
            key = ("small_" + name) if rows is small else name
            key = key + "_multi" if key + "_multi" in rows else key
            if key in rows:
                ax.plot([float(rows[key]["entities"]) / float(rows[key]["entity_step_ratio"])],
                        [float(rows[key]["t_n"])], marker, color=colours[name], mfc="none" if marker == "o" else None)
        r_p, V_p = ratio(name, 0.040, 0.0672, 0.025)
        ax.plot([0.6 * V_p / (math.pi / 6 * DP2 ** 3)], [ptn], "*", color=colours[name], ms=12)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("bed size [CG l = 2 grains]")
    ax.set_ylabel("t_n (cost against CG l = 2)")
    ax.set_title("Conical hopper: where MCG pays\n(o reduced size, s paper size: protocol; * paper Table 7; "
                 "x rule at the reduced size)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "where_mcg_pays.png"), dpi=120)
    with open(os.path.join(HERE, "where_mcg_pays.csv"), "w", newline="") as f:
        f.write("# command: validation/conical_hopper/where_mcg_pays.py (the rule's curve; the per-entity factor "
                "from cost_paper.csv)\n")
        w = csv.DictWriter(f, list(out[0]))
        w.writeheader()
        w.writerows(out)
    for name in PAPER:
        r, _ = ratio(name, 0.040, 0.0672, 0.025)
        rs, _ = ratio(name, 0.010, 0.035, 0.010)
        print("%-8s entities ratio: paper size %.4f, reduced %.4f" % (name, r, rs))


if __name__ == "__main__":
    main()
