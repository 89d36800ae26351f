#!/usr/bin/env python3
"""Rectangular hopper with a Hertz material (model hertz/cg), reduced size: no CG, CG l=2,
CG l=4 and MCG 4/2/1 (the example's defaults, zones at the paper's 0.02 / 0.01 m), and the
same with cohesion (cohesion sjkr/cg).

  validation/hertz_hopper/run_ladder.py [--tend 0.3] [--only NAME ...] [--seeds N] [--plot-only]

The material: E = 2.5e7 Pa, nu = 0.3 (examples/rectangular_hopper/model.hertz.in), which gives
two primaries the collision time of the linear ladder's kn = 1000 N/m at an impact speed of
0.5 m/s; restitution, friction and rolling resistance as the linear ladder
(validation/rectangular_hopper/). Scaling l2 (E unchanged with the factor). The cohesive
variants add cohesion sjkr/cg between grains with k = 1.2e5 J/m^3: the pull-off force of two
primaries, (2 pi^3 / 3) k^3 R*^2 / E*^2 = 1.2e-5 N, is 0.92 times a primary's weight (Bond
number 0.92); under l2 it grows as l^2, so the Bond number of a grain of factor l is 0.92 / l.
Runs live in runs/<name>[_s<k>]/ (not committed); results.csv and the figures are written here.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    from mcgtools import hopper_ladder as L
except ImportError:
    sys.exit("run_ladder.py: needs the project's Python helpers: run it with .venv/bin/python (scripts/setup makes it) "
             "or with PYTHONPATH=scripts")

SEEDS = [32452867, 15485941, 86028157]  # of the filling (insert/pack), the linear ladder's
HERTZ = dict(model="hertz")
COH = dict(model="hertz", coh="1.2e5")

VARIANTS = [
    L.Variant("nocg", "no CG", dict(mode="nocg", **HERTZ), 1.0, 1.0, seeds=SEEDS[:2]),
    L.Variant("cg2", "CG l=2", dict(mode="cg", l="2", **HERTZ), 2.0, 2.0),
    L.Variant("cg4", "CG l=4", dict(mode="cg", l="4", **HERTZ), 4.0, 4.0),
    # the linear example's growth cap, 0.1 % of the diameter: under this material the bed's resting
    # overlaps near the slot reach it, and it holds the growers
    L.Variant("mcg421", "MCG 4/2/1, cap 0.1%", dict(mode="mcg", l="4", thr="0.001", **HERTZ), 1.0, 4.0,
              seeds=SEEDS[:2]),
    # the example's default with -var model hertz: the paper's threshold, 1.5 %
    L.Variant("mcg421_thr15", "MCG 4/2/1, cap 1.5%", dict(mode="mcg", l="4", thr="0.015", **HERTZ), 1.0, 4.0,
              seeds=SEEDS),
    L.Variant("nocg_coh", "no CG, cohesive", dict(mode="nocg", **COH), 1.0, 1.0, main=False),
    L.Variant("cg2_coh", "CG l=2, cohesive", dict(mode="cg", l="2", **COH), 2.0, 2.0, main=False),
    L.Variant("cg4_coh", "CG l=4, cohesive", dict(mode="cg", l="4", **COH), 4.0, 4.0, main=False),
    L.Variant("mcg421_coh", "MCG 4/2/1, cohesive, cap 0.1%", dict(mode="mcg", l="4", thr="0.001", **COH), 1.0, 4.0, main=False),
    L.Variant("mcg421_coh_thr15", "MCG 4/2/1, cohesive, cap 1.5%", dict(mode="mcg", l="4", thr="0.015", **COH), 1.0,
              4.0, main=False),
]

CASE = L.Case(HERE, "rectangular_hopper", "in.rectangular_hopper", VARIANTS,
              dt_of_lmin=lambda lmin: 3.2e-6 * lmin,
              size_note="size small (16 mm slab periodic in y, 60 mm fill), Hertz material",
              title="Rectangular hopper, Hertz material (periodic slab)", lmax_color=4, ref_label="no CG")

if __name__ == "__main__":
    L.main(CASE)
