#!/usr/bin/env python3
"""Conical-hopper validation ladder (Brandt et al. 2024, sections 4.2 and 5.2), reduced size.

  validation/conical_hopper/run_ladder.py [--tend 0.25] [--t0 0.08] [--np 1] [--only NAME ...] [--plot-only]

Runs the reference CG l=2, CG l=4, CG l=8, MCG 8/4/2 at the paper's two zone placements,
MCG 16/8/4, and the zone-placement study (MCG 8/4/2 with the finest zone at 1.25
orifice sizes above the orifice: 1.25, 2.5, 3.75), one after the other with the same binary, rank count and
machine, and writes results.csv and the figures (see scripts/mcgtools/hopper_ladder.py) here.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from mcgtools import hopper_ladder as L
except ImportError:  # scripts/setup makes .venv know scripts/mcgtools
    sys.exit("run_ladder.py: needs the project's Python helpers: run it with .venv/bin/python (scripts/setup makes it) "
             "or with PYTHONPATH=scripts")

D0 = 0.004  # orifice diameter [m]: zone distances are given in orifice sizes
SEEDS = [32452867, 15485941]  # of the filling (the first is the input's default)


def mcg(name, l, z1, z2, label, paper=None, tnorm=None, study=True, thr="0.001", seeds=None, **var):
    # the rungs that name no growth rate ran at 0.1 % (the default before the rate03 rungs)
    var.setdefault("grate", "0.001")
    # growth looks every 10 steps (fix mcg/factor's default) unless the rung says: the rungs
    # that name none ran at 10, before the example's default became 30
    var.setdefault("gevery", "10")
    v = L.Variant(name, label, dict(mode="mcg", l=str(l), z1=str(z1), z2=str(z2), thr=thr, **var), l / 4.0, float(l),
                  paper_delta=paper, paper_tnorm=tnorm, zone_dist=(z2 / D0) if study else None,
                  main=not label.startswith("MCG 8/4/2 (z2"), seeds=seeds)
    v.group = "MCG 8/4/2, threshold 0.1 %"
    return v


VARIANTS = [
    L.Variant("cg2", "CG l=2", dict(mode="cg", l="2"), 2.0, 2.0, paper_delta=0.0, paper_tnorm=1.0),
    L.Variant("cg4", "CG l=4", dict(mode="cg", l="4"), 4.0, 4.0, paper_delta=-0.213, paper_tnorm=0.125),
    L.Variant("cg8", "CG l=8", dict(mode="cg", l="8"), 8.0, 8.0, paper_delta=-0.459, paper_tnorm=0.014),
    # the paper's placements, read as heights above the orifice entrance (see the example's
    # README); growth threshold 0.1 % (the paper's 1.5 % over-predicts: validation/README.md)
    mcg("mcg842", 8, 0.03, 0.015, "MCG 8/4/2 (1)", -0.005, 0.040),
    mcg("mcg842b", 8, 0.025, 0.01, "MCG 8/4/2 (2)", -0.005, 0.022),
    mcg("mcg1684", 16, 0.025, 0.01, "MCG 16/8/4", -0.208, 0.004, study=False),
    # zone-placement study: with the two above, the finest zone at 1.25, 2.5 and 3.75 orifice sizes
    mcg("mcg842_z05", 8, 0.02, 0.005, "MCG 8/4/2 (z2 1.25 d0)"),
    # the paper's growth threshold, for comparison
    mcg("mcg842_thr15", 8, 0.03, 0.015, "MCG 8/4/2 (1) thr 1.5%", study=False, thr="0.015"),
    # the relax rule's growth rate 0.03 % of the diameter per collision time (the default since
    # these runs; the rungs above ran at 0.1 %)
    mcg("mcg842_rate03", 8, 0.03, 0.015, "MCG 8/4/2 (1) rate 0.03%", study=False, grate="0.0003"),
    mcg("mcg842b_rate03", 8, 0.025, 0.01, "MCG 8/4/2 (2) rate 0.03%", study=False, grate="0.0003"),
    # the same with growth looks every 30 steps (the example's default since these runs)
    mcg("mcg842_rate03_every30", 8, 0.03, 0.015, "MCG 8/4/2 (1) rate 0.03%, looks every 30", study=False,
        grate="0.0003", gevery="30"),
    mcg("mcg842b_rate03_every30", 8, 0.025, 0.01, "MCG 8/4/2 (2) rate 0.03%, looks every 30", study=False,
        grate="0.0003", gevery="30"),
    # the children's spin at birth at the example's defaults, two seeds each (the comparison of
    # validation/spin_at_birth.py): the default rule, the paper's (growth_spin omega), spin rigid
    mcg("mcg842_spin_default", 8, 0.03, 0.015, "MCG 8/4/2 (1) defaults, default spin", study=False,
        grate="0.0003", gevery="30", seeds=SEEDS),
    mcg("mcg842_spin_paper", 8, 0.03, 0.015, "MCG 8/4/2 (1) defaults, the paper's spin", study=False,
        grate="0.0003", gevery="30", gspin="omega", seeds=SEEDS),
    mcg("mcg842_spin_rigid", 8, 0.03, 0.015, "MCG 8/4/2 (1) defaults, spin rigid", study=False,
        grate="0.0003", gevery="30", spin="rigid", seeds=SEEDS),
    # geometry-adaptive MCG (fix mcg/adapt, no zones): refine where N = (distance to the orifice's
    # entrance + d0) / (l d_p) < 15, coarsen where N > 40; rate 0.03 % (the default)
    mcg("mcg842_adapt", 8, 0.03, 0.015, "MCG 8/4/2 adaptive (N < 15)", study=False, grate="0.0003", adapt="1"),
]

CASE = L.Case(HERE, "conical_hopper", "in.conical_hopper", VARIANTS,
              dt_of_lmin=lambda lmin: 4e-6,  # l3 scaling: one collision time, one step for all
              size_note="size small (cylinder 10 mm, fill 35 mm above the orifice, dt 4e-6 s)",
              title="Conical hopper (reduced)", lmax_color=16, ref_label="CG l=2", slice_=("y", 0.0015),
              tend=0.25, t0=0.08)

if __name__ == "__main__":
    L.main(CASE)
