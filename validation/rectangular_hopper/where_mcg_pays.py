#!/usr/bin/env python3
"""Where MCG pays in the rectangular hopper: t_n against the height of the bed.

  validation/rectangular_hopper/where_mcg_pays.py      (writes where_mcg_pays.png and where_mcg_pays.csv)

The rule, as for the conical hopper: an MCG run costs its entities against no CG's, times its
cost per entity and step. In a box of constant cross-section filled to H above the floor, MCG
4/2/1 with zones at z2 < z1 holds (min(H, z2) + (min(H, z1) - z2) / 8 + (H - z1) / 64) / H
entities per primary particle (the same packing at every level). The curves are that ratio for
fill heights from 0.03 to 0.6 m times a per-entity cost the protocol measured: in the paper's
box (cost_paper.csv, both runs from their own state 0.1 s into the discharge) and on the reduced
slab (cost_small.csv); the per-entity cost is lower in the box, whose no-CG reference of 270,000
grains no longer runs from the processor's caches. The points are the protocol's t_n of the
reduced slab (60 mm) and of the paper's box (0.16 m), at their measured entity ratios, and the
paper's own reference bed (960,000 grains in the 40 x 40 mm box: some 0.5 m, Table 1), where
the rule alone is drawn (with the box's per-entity cost).
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from mcgtools.tables import read_variants
except ImportError:
    sys.exit("where_mcg_pays.py: run it with .venv/bin/python (scripts/setup makes it) or with PYTHONPATH=scripts")
Z1, Z2 = 0.02, 0.01          # the paper's zone heights [m]
W, D, DP, PHI = 0.04, 0.04, 0.001, 0.6
PAPER_GRAINS = 960000        # Table 1
H_SMALL, H_BOX = 0.06, 0.16


def ratio(H):
    """MCG 4/2/1 entities per primary in a box filled to H"""
    return (min(H, Z2) + max(0.0, min(H, Z1) - Z2) / 8.0 + max(0.0, H - Z1) / 64.0) / H



def main():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("where_mcg_pays.py: needs matplotlib (run it with .venv/bin/python)")
    cost = read_variants(os.path.join(HERE, "cost_small.csv"))
    box = read_variants(os.path.join(HERE, "cost_paper.csv"))
    if "small_mcg421" not in cost:
        sys.exit("cost_small.csv has no small_mcg421 row: run scripts/bench/cost.py on cost_small.json first")
    if "mcg421" not in box:
        sys.exit("cost_paper.csv has no mcg421 row: run scripts/bench/cost.py on cost_paper.json first")
    best = min((r for n, r in cost.items() if n.startswith("small_mcg421")), key=lambda r: float(r["t_n"]))
    slab_pe = float(best["per_entity"])
    per_entity = float(box["mcg421"]["per_entity"])
    h_paper = PAPER_GRAINS * 3.14159265 / 6 * DP ** 3 / (PHI * W * D)
    rows = []
    hs = [0.03 + k * 0.005 for k in range(115)]
    for h in hs:
        rows.append(dict(fill_height_m="%.3f" % h, rule_entities="%.4f" % ratio(h),
                         rule_t_n="%.4f" % (ratio(h) * per_entity), rule_t_n_slab="%.4f" % (ratio(h) * slab_pe),
                         point=""))
    pts = [("reduced slab, protocol", H_SMALL, float(best["entity_step_ratio"]), float(best["t_n"])),
           ("paper box, protocol (bin)", H_BOX, float(box["mcg421"]["entity_step_ratio"]), float(box["mcg421"]["t_n"])),
           ("paper's reference bed (rule)", h_paper, ratio(h_paper), ratio(h_paper) * per_entity)]
    for label, h, e, t in pts:
        rows.append(dict(fill_height_m="%.3f" % h, rule_entities="%.4f" % ratio(h),
                         rule_t_n="%.4f" % (ratio(h) * per_entity), rule_t_n_slab="%.4f" % (ratio(h) * slab_pe),
                         point="%s: entities %.4f, t_n %.4f" % (label, e, t)))
    with open(os.path.join(HERE, "where_mcg_pays.csv"), "w", newline="") as f:
        f.write("# command: validation/rectangular_hopper/where_mcg_pays.py; per-entity cost %.3f (cost_paper.csv, "
                "mcg421), slab %.3f (cost_small.csv, %s)\n" % (per_entity, slab_pe, best["variant"]))
        w = csv.DictWriter(f, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(hs, [ratio(h) * per_entity for h in hs], "-", color="C0",
            label="rule: entities x %.2f per entity (the box's)" % per_entity)
    ax.plot(hs, [ratio(h) * slab_pe for h in hs], ":", color="C0",
            label="rule: entities x %.2f per entity (the slab's)" % slab_pe)
    ax.plot(hs, [ratio(h) for h in hs], "--", color="C0", alpha=0.6, label="entities per primary (rule)")
    marks = {"reduced slab, protocol": ("o", "C1"), "paper box, protocol (bin)": ("s", "C2"),
             "paper's reference bed (rule)": ("^", "C3")}
    for label, h, e, t in pts:
        m, c = marks[label]
        ax.plot([h], [e], m, mfc="none", color=c)
        ax.plot([h], [t], m, color=c, label="%s: t_n %.3f" % (label, t))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("fill height H [m] (zones at %.2f and %.2f m)" % (Z2, Z1))
    ax.set_ylabel("t_n against no CG (filled: t_n; open: entities)")
    ax.set_title("Rectangular hopper, MCG 4/2/1: where it pays")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "where_mcg_pays.png"), dpi=120)
    print("wrote where_mcg_pays.csv and where_mcg_pays.png; per entity %.3f" % per_entity)


if __name__ == "__main__":
    main()
