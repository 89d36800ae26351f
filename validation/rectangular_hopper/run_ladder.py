#!/usr/bin/env python3
"""Rectangular-hopper validation ladder (Brandt et al. 2024, sections 4.1 and 5.1), reduced size.

  validation/rectangular_hopper/run_ladder.py [--tend 0.3] [--np 1] [--only NAME ...] [--seeds N] [--plot-only]

Runs no CG, CG l=2, CG l=4 and MCG 4/2/1 (zones at the paper's 0.02 / 0.01 m): with the relax
growth rule at the paper's growth threshold (1.5 %) and at 0.1 %, with the paper's threshold
rule at 1.5 %, with the relax rule at 1.5 % and a growth rate of 0.1 %, and at 0.03 %; then
the zone-placement study (MCG 4/2/1, threshold 0.1 %, the zones moved toward the slot and
away from it), one after the other with the same binary, rank count and machine, and writes
results.csv and the figures (see scripts/mcgtools/hopper_ladder.py) here. No CG and the two relax
variants at the zones of the paper run with three seeds of the filling (runs/<name>_s<k>;
seed runs already finished are kept; --seeds N: only the first N), the two other 1.5 %
variants with the first seed.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from mcgtools import hopper_ladder as L
except ImportError:  # scripts/setup makes .venv know scripts/mcgtools
    sys.exit("run_ladder.py: needs the project's Python helpers: run it with .venv/bin/python (scripts/setup makes it) "
             "or with PYTHONPATH=scripts")

S = 0.01  # slot width [m]: zone distances are given in slot widths
SEEDS = [32452867, 15485941, 86028157]  # of the filling (insert/pack); the first is the input's default


def mcg(name, z1, z2, main, thr="0.001", label=None, paper=None, seeds=None, **var):
    """MCG 4/2/1 with zones below z1 and z2; var: further input variables (grule, grate, gevery). The
    rungs that name no growth rate ran at 0.1 % of the diameter per collision time, the default
    until the 0.03 % runs below made 0.03 % the default: they keep 0.1 %."""
    var.setdefault("grate", "0.001")
    study = thr == "0.001" and var.get("grule", "relax") == "relax" and set(var) <= {"grule", "grate"} and var["grate"] == "0.001"
    # growth looks every 10 steps (fix mcg/factor's default) unless the rung says: the rungs
    # that name none ran at 10 (or every step, before growth_every existed), before the
    # example's default became 30
    var.setdefault("gevery", "10")
    v = L.Variant(name, label or "MCG 4/2/1 (z2 %.2g S)" % (z2 / S),
                  dict(mode="mcg", l="4", z1=str(z1), z2=str(z2), thr=thr, **var), 1.0, 4.0, paper_delta=paper,
                  paper_tnorm=None, main=main, seeds=seeds, zone_dist=z2 / S if study else None)
    v.group = "MCG 4/2/1, threshold 0.1 %"
    return v


VARIANTS = [
    L.Variant("nocg", "no CG", dict(mode="nocg"), 1.0, 1.0, paper_delta=0.0, seeds=SEEDS),
    # the rolling-resistance model of the reference (the paper's source may not use CDT): the
    # elastic-plastic spring-dashpot torque (EPSD2) and none, first seed
    L.Variant("nocg_epsd2", "no CG, rolling EPSD2", dict(mode="nocg", rolling="epsd2"), 1.0, 1.0, main=False,
              seeds=SEEDS[:1]),
    L.Variant("nocg_norolling", "no CG, no rolling resistance", dict(mode="nocg", rolling="off"), 1.0, 1.0,
              main=False, seeds=SEEDS[:1]),
    L.Variant("cg2", "CG l=2", dict(mode="cg", l="2"), 2.0, 2.0, paper_delta=-0.259),
    L.Variant("cg4", "CG l=4", dict(mode="cg", l="4"), 4.0, 4.0, paper_delta=-0.594),
    # the relax growth rule (rate 0.1 % of the diameter per collision time) with the
    # paper's growth threshold (1.5 % of the diameter) and with 0.1 % as the cap
    mcg("mcg421_thr15", 0.02, 0.01, True, thr="0.015", label="MCG 4/2/1 relax, cap 1.5%, rate 0.1%", paper=-0.018,
        seeds=SEEDS, grule="relax"),
    mcg("mcg421", 0.02, 0.01, True, label="MCG 4/2/1 relax, cap 0.1%, rate 0.1%", paper=-0.018, seeds=SEEDS, grule="relax"),
    # the paper's threshold rule at its threshold
    mcg("mcg421_thr15_threshold", 0.02, 0.01, True, thr="0.015", label="MCG 4/2/1 paper rule, 1.5%",
        paper=-0.018, seeds=SEEDS[:1], grule="threshold"),
    # the relax rule growing at 1.5 % of the diameter per collision time (the threshold as the
    # rate), and at 0.1 % evaluated every step: both ran before growth_every (10) existed, so
    # every step; a rerun would evaluate every 10 steps
    mcg("mcg421_thr15_rate15", 0.02, 0.01, False, thr="0.015", label="relax, cap and rate 1.5%",
        seeds=SEEDS[:2], grule="relax", grate="0.015"),
    mcg("mcg421_every1", 0.02, 0.01, False, label="relax, cap 0.1%, every step", seeds=SEEDS[1:2],
        grule="relax"),
    mcg("mcg421_thr003", 0.02, 0.01, False, thr="0.0003", label="MCG 4/2/1 thr 0.03%"),
    # the relax rule's growth rate 0.03 % of the diameter per collision time (the default since
    # these runs) beside 0.1 % (the rungs above)
    mcg("mcg421_rate03", 0.02, 0.01, True, label="relax, cap 0.1%, rate 0.03%", seeds=SEEDS,
        grule="relax", grate="0.0003"),
    mcg("mcg421_thr15_rate03", 0.02, 0.01, True, thr="0.015", label="relax, cap 1.5%, rate 0.03%",
        seeds=SEEDS, grule="relax", grate="0.0003"),
    mcg("mcg421_rate03_every30", 0.02, 0.01, False, label="relax, cap 0.1%, rate 0.03%, looks every 30",
        seeds=SEEDS, grule="relax", grate="0.0003", gevery="30"),
    mcg("mcg421_thr15_rate03_every30", 0.02, 0.01, False, thr="0.015", label="relax, cap 1.5%, rate 0.03%, looks every 30",
        seeds=SEEDS, grule="relax", grate="0.0003", gevery="30"),
    # the refinement zones' passes every 200 steps instead of 50: each pass that refines
    # something forces a neighbour build (most of an MCG run's builds); an entity moves some
    # 0.1 d_p in 200 steps here
    # the children's spin at birth (fix mcg/refine spin; growth_spin of fix mcg/factor), at the
    # example's defaults: the default rule (the paper's spin once grown, I omega kept while
    # growing: born (r_reg / r_start)^2 = 13.9 x faster), the paper's own (born at 2 omega and
    # kept at that while growing: growth_spin omega) and spin rigid (the children move as the
    # parent's rigid body: its angular momentum kept, no surface faster than the parent's)
    mcg("mcg421_spin_paper", 0.02, 0.01, False, label="defaults, the paper's spin (2 omega while growing)",
        seeds=SEEDS, grule="relax", grate="0.0003", gevery="30", gspin="omega"),
    mcg("mcg421_spin_rigid", 0.02, 0.01, False, label="defaults, spin rigid", seeds=SEEDS, grule="relax",
        grate="0.0003", gevery="30", spin="rigid"),
    # the same defaults with the zones there while the hopper fills and settles: the bed opens
    # refined and grown (no opening transient of a bed refined in place)
    mcg("mcg421_zs_defaults", 0.02, 0.01, False, label="defaults, zones while settling", seeds=SEEDS, grule="relax",
        grate="0.0003", gevery="30", zsettle="1"),
    mcg("mcg421_rate03_z200", 0.02, 0.01, False, label="relax, cap 0.1%, rate 0.03%, zone passes every 200",
        seeds=SEEDS, grule="relax", grate="0.0003", zevery="200"),
    mcg("mcg421_thr15_rate03_z200", 0.02, 0.01, False, thr="0.015", label="relax, cap 1.5%, rate 0.03%, zone passes every 200",
        seeds=SEEDS, grule="relax", grate="0.0003", zevery="200"),
    mcg("mcg421_rate3", 0.02, 0.01, False, label="relax, cap 0.1%, rate 0.3%", seeds=SEEDS[:1],
        grule="relax", grate="0.003"),
    # geometry-adaptive MCG (fix mcg/adapt, no zones): refine where N = (distance to the slot + S) /
    # (l d_p) < 15, coarsen where N > 40; cap 0.1 %, rate 0.03 % (the defaults)
    mcg("mcg421_adapt", 0.02, 0.01, True, label="MCG 4/2/1 adaptive (N < 15)", seeds=SEEDS, grule="relax",
        grate="0.0003", adapt="1"),
    mcg("mcg421_adapt10", 0.02, 0.01, True, label="MCG 4/2/1 adaptive (N < 10)", seeds=SEEDS, grule="relax",
        grate="0.0003", adapt="1", aref="10"),
    # the paper's mixing of the contact parameters (the mean of the dampings) for mixed factors
    mcg("mcg421_params", 0.02, 0.01, False, label="relax, cap 0.1%, mixing params", seeds=SEEDS[:1],
        mixing="params"),
    # the refinement pattern turned by a random rotation for each parent (orient random)
    mcg("mcg421_rot", 0.02, 0.01, False, label="relax, cap 0.1%, pattern turned", seeds=SEEDS,
        grule="relax", orient="random"),
    mcg("mcg421_thr15_rot", 0.02, 0.01, False, thr="0.015", label="relax, cap 1.5%, pattern turned",
        seeds=SEEDS, grule="relax", orient="random"),
    # the zones there while the hopper fills and settles (zsettle): no bed refined in place
    mcg("mcg421_zs", 0.02, 0.01, False, label="relax, cap 0.1%, zones while settling", seeds=SEEDS,
        grule="relax", zsettle="1"),
    mcg("mcg421_thr15_zs", 0.02, 0.01, False, thr="0.015", label="relax, cap 1.5%, zones while settling",
        seeds=SEEDS, grule="relax", zsettle="1"),
    # controls: growth that does no work (free); the bed refined to l = 1 while it settles and
    # discharged with no zones (settleref)
    mcg("mcg421_free", 0.02, 0.01, False, label="MCG 4/2/1 free growth (no work)", seeds=SEEDS[:1], grule="free"),
    mcg("mcg421_settleref", 0.02, 0.01, False, label="refined while settling, no zones", seeds=SEEDS[:1],
        settleref="1"),
    # ablation at the paper's threshold 1.5 %: the earlier transitions (touching pattern, threshold
    # rule, omega kept while growing) and each of the three changes alone; all three together
    # is mcg421_thr15
    mcg("abl_old", 0.02, 0.01, False, thr="0.015", label="earlier transitions", seeds=SEEDS[:1],
        grule="threshold", gspin="omega", pattern="touching", lost="warn"),
    mcg("abl_pattern", 0.02, 0.01, False, thr="0.015", label="sibling-free pattern only", seeds=SEEDS[:1],
        grule="threshold", gspin="omega", pattern="paper", lost="warn"),
    mcg("abl_rule", 0.02, 0.01, False, thr="0.015", label="relax rule only", seeds=SEEDS[:1],
        grule="relax", gspin="omega", pattern="touching"),
    mcg("abl_spin", 0.02, 0.01, False, thr="0.015", label="I omega kept only", seeds=SEEDS[:1],
        grule="threshold", gspin="keep", pattern="touching", lost="warn"),
    # zone-placement study (threshold 0.1 %)
    mcg("mcg421_z2", 0.04, 0.02, False, seeds=SEEDS),
    mcg("mcg421_thr15_z2", 0.04, 0.02, False, thr="0.015", label="MCG 4/2/1 relax, cap 1.5% (z2 2 S)", seeds=SEEDS),
    mcg("mcg421_z15", 0.03, 0.015, False),
    mcg("mcg421_z075", 0.015, 0.0075, False),
    mcg("mcg421_z05", 0.01, 0.005, False),
]

# cost.png: t_n by the cost protocol (cost_small.csv) of the variants it timed
COST = ("cost_small.csv", {"mcg421_rate03_every30": "small_mcg421"})

CASE = L.Case(HERE, "rectangular_hopper", "in.rectangular_hopper", VARIANTS, cost=COST,
              dt_of_lmin=lambda lmin: 3.2e-6 * lmin,  # l2 scaling: the step grows with the finest factor
              size_note="size small (16 mm slab periodic in y, 60 mm fill)", title="Rectangular hopper (periodic slab)",
              lmax_color=4, ref_label="no CG")

if __name__ == "__main__":
    L.main(CASE)
