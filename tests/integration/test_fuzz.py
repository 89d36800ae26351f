"""Seeded fuzz test of multi-level coarse graining: short random scenes, each checked for the
invariants that hold whatever the scene.

A scene is a function of the seed and its index only (random.Random(seed * 1000003 + k)): a
failure prints "scene k of seed S: <parameters>", and
    MCG_FUZZ_SEED=S MCG_FUZZ_ONLY=k MCG_FUZZ_KEEP=1 python3 -m unittest -v test_fuzz
runs that scene alone and keeps its folder. MCG_FUZZ_SCENES sets the number of scenes (default
30, the CI setting); scripts/bench/fuzz.py runs hundreds and prints a summary per kind.

What a scene draws (scene() below): 1 or 2 processors (processors 2 1 1, 1 2 1, 1 1 2 or
automatic); contact law l2, l3, sds or sds-fric, mixing restitution or params; growth rule relax,
threshold or free with threshold 0.001, 0.005 or 0.015 and at times growth_every, growth_steps,
growth_rate, growth_spin omega; gravity or none; each side periodic or closed
by primitive walls, the floor primitive or a mesh; one primary diameter, or a second atom type
with its own (0.7 or 1.5 dp); a factor ladder of 1 to 3 bed levels 2^(j/3) (j = 0..12, factors
1..16, the cbrt(2) steps included) and 1 to 3 zones (blocks or cylinders, crossing the box's
sides at will; refinement at most 3 steps below the finest and 6 below the coarsest bed level,
coarsening at most 3 steps above the coarsest; every 1..250 steps; orient random, pattern
touching, search 1.5 or 3 at times), all levels of a scene within 9 steps (an l^3 ratio of
512); a bed inserted by insert/pack (number-weighted levels, volume fraction 0.08..0.35, at
rest, random, drifting, or spinning) and/or up to 16 single entities with random velocities
(up to 0.5 m/s per component), at most 300 entities at the start and 600 reachable by
refinement; a box of 3..6 coarsest diameters; 3000..8000 steps in 1 to 3 runs (between two, a
zone removed, or redefined with a new target and period), at times a restart between two runs
(write_restart, and a second input script that reads it); atom map array or hash; neighbour
checks every step or every 5. The time step is the largest
that keeps dt <= 0.05 of the shortest undamped collision time over every pair of levels and
types the scene can reach (mixed pairs included, as hooke/cg computes them; it warns above 0.1)
and the dashpot at gamma dt / m_eff <= 0.5 (it refuses at 2) under the scene's mixing rule.

What each scene asserts:
- the run succeeds: no ERROR (with fix mcg/factor's default 'lost error' a lost entity stops
  the run), no time-step warning of hooke/cg;
- total mass within a relative 1e-12 (the round-off of the sum), every 50 steps and at the end;
- represented primary particles f_cg[2] exactly, and equal to the sum over the levels of
  count x l^3;
- linear momentum, in scenes without gravity and with every side periodic, within 1e-12 of
  sum m|v| (its largest value in the run, and at least M x 0.1 m/s for beds at rest): the
  round-off of pair forces that cancel (across periodic sides each side of a contact is
  computed on its own) and of the zones' mass-weighted velocities;
- no NaN or inf in the output and the tracked state; entity centres inside the walls;
- every factor present (levels, per-entity extremes) on the ladder: l >= 1 and log2(l^3) an
  integer within 1e-6, inside the scene's reach; no diameter above its regular l dp(type), and
  f_cg[6] equal to the entities below it;
- a restart keeps the entities, the represented particles, the shrunk ones, the refinement
  and coarsening counts and the growth work (f_cg[10]) exactly, and the mass;
- energy: the kinetic energy (translation and rotation) at every 50th step at most the start's,
  plus growth's work (f_cg[10]), plus what the level changes added (the audit, f_cg[11], [12],
  [14], [15], [17], and g f_cg[20], the potential energy of a coarsening's placement at one
  partner's place), plus the potential energy given up since, within 1 % of the largest such
  budget (mcg_scenes.assert_energy_budget); break caught: energy put in that neither growth's work
  nor the audit accounts for (the audit dropped, a child born overlapping a stranger);
- every entity's mass is the regular mass rho pi/6 (l dp)^3 of its factor (relative 1e-9);
- overlaps: each contact, sampled every 5 steps, below 0.2 of the smaller current diameter of
  the two; the largest pair overlap at every step below 0.2 of the largest regular diameter;
  every wall overlap at every step below 0.2 of the entity's diameter. Reason: the peak overlap
  of a linear spring-dashpot impact at approach speed u is at most u sqrt(m_eff / kn); for every
  law, factor pair and wall contact here sqrt(m_eff / kn) / d_smaller <= sqrt(m_p / kn_p) / dp =
  0.036 s/m (0.044 for the 1.5 dp type; l3 and SDS less for l > 1), so entities up to 2 m/s
  meeting head-on stay below 0.18, the growth caps add at most 0.015, the static loads of these
  short beds 1e-3. With dt <= 0.05 t_c a collision spans at least 4 samples, and the sampled
  peak is within 8 % of the true one. Faster entities come mostly from the work of growth: the
  threshold rule, the paper's, re-inflates a grower to the threshold every step and so pushes
  its neighbours with kn x threshold x d over the whole growth distance (fix mcg/factor,
  Growth), which gives several m/s, under l3 and SDS with large factors tens of m/s (the kinetic
  energy stays within its budget, see above); the relax rule at growth_rate 0.1 some m/s;
  and from falls, and light entities driven by heavy ones. There the bound grows in proportion
  to the largest speed seen (0.2 x v_max / 2 m/s).
"""
import argparse
import collections
import json
import math
import os
import random
import shutil
import sys
import tempfile
import time
import unittest

from mcgtools.revision import git_revision, machine

import mcg_harness as H
from mcg_scenes import BUDGET, DP, G, KN, RHO, base, floor_stl, single

DEFAULT_SEED = 20240
DEFAULT_SCENES = 30
E_P = 0.9                          # restitution of base()
J_MAX = 12                         # factors 2^(j/3), j = 0..12: 1 .. 16
SPAN_MAX = 9                       # largest l^3 ratio of a scene: 2^9 (e.g. 1 .. 8)
ENTITIES_MAX = 600                 # most entities a scene can reach (refinement included)
BED_MAX = 300                      # most entities at the start
DT_FRACTION = 0.05                 # dt <= this x the shortest collision time of the ladder
DASHPOT_MAX = 0.5                  # gamma dt / m_eff of every level pair (unstable at 2)
SAMPLE = 5                         # per-contact overlaps every SAMPLE steps
ENERGY_TOL = 0.01                  # kinetic energy above its budget / the largest budget (mcg_scenes)
OVERLAP_MAX = 0.2                  # largest overlap / smaller diameter of the contact, up to
V_SANE = 2.0                       # this largest entity speed [m/s]; beyond, the bound grows with it
REL = 1e-12                        # round-off bound of mass and momentum
V_FLOOR = 0.1                      # momentum scale sum m|v|, at least M x this [m/s]


def factor(j):
    return 2.0 ** (j / 3.0)


def _r(x, n=6):
    return float("%.*g" % (n, x))


# ---------------------------------------------------------------- the contact laws, as the plugin

def same_set(law, l):
    """(kn, e) of two entities of factor l"""
    n = l ** 3
    if law == "l2":
        return l * KN, E_P
    if law == "l3":
        return n * KN, E_P
    return n * KN, max(1e-6, E_P ** math.sqrt(n))   # sds, sds-fric


def zeta(e):
    return 0.0 if e >= 1.0 else -math.log(e) / math.sqrt(math.pi ** 2 + math.log(e) ** 2)


def timestep(law, mixing, species):
    """dt <= DT_FRACTION x the shortest undamped collision time over every pair of species
    (dp, j) in the ladder (mixed factors: mean kn and e, regular masses) and the dashpot far
    from its stability limit gamma dt / m_eff = 2 under the scene's mixing rule, as
    physics/cg_scaling.h computes them (kn of every type pair is KN)"""
    tc_min, rate_max = float("inf"), 0.0
    for dpa, a in species:
        for dpb, b in species:
            la, lb = factor(a), factor(b)
            ma, mb = RHO * math.pi / 6 * (la * dpa) ** 3, RHO * math.pi / 6 * (lb * dpb) ** 3
            meff = ma * mb / (ma + mb)
            (ka, ea), (kb, eb) = same_set(law, la), same_set(law, lb)
            kn, e = (ka, ea) if a == b else (0.5 * (ka + kb), 0.5 * (ea + eb))
            tc_min = min(tc_min, math.pi * math.sqrt(meff / kn))
            gamma = 2 * zeta(e) * math.sqrt(meff * kn)
            if mixing == "params" and a != b:
                gamma = 0.5 * (2 * zeta(ea) * math.sqrt(0.5 * ma * ka) + 2 * zeta(eb) * math.sqrt(0.5 * mb * kb))
            rate_max = max(rate_max, gamma / meff)
    dt = min(DT_FRACTION * tc_min, DASHPOT_MAX / rate_max)
    mant = 10 ** math.floor(math.log10(dt))
    return float("%.2g" % (math.floor(dt / mant * 10) / 10 * mant)), tc_min


# ---------------------------------------------------------------- the scene generator

def scene(seed, k):
    """the parameters of scene k of seed `seed` (a dict of plain values)"""
    r = random.Random(seed * 1000003 + k)
    p = dict(seed=seed, scene=k)
    p["np"] = 2 if r.random() < 0.3 else 1
    p["law"] = r.choice(["l2", "l3", "sds", "sds-fric"])
    p["mixing"] = "params" if r.random() < 0.25 else "restitution"
    # growth: threshold and rule, how often and how fast
    p["rule"] = r.choice(["relax", "threshold", "free"])
    p["threshold"] = r.choice([0.001, 0.005, 0.015])
    p["growth"] = {}
    if p["rule"] != "threshold" and r.random() < 0.7:
        p["growth"]["growth_every"] = r.choice([1, 3, 10, 25])
    if r.random() < 0.3:
        p["growth"]["growth_steps"] = r.choice([2, 4, 10])
    if p["rule"] == "relax" and r.random() < 0.3:
        p["growth"]["growth_rate"] = r.choice([0.0001, 0.01, 0.1])
    # two draws that once chose a neighbour-list scheme, kept so that every seed's scenes stay
    # the scenes they were
    if r.random() < 0.3 and r.random() < 0.5:
        r.choice([1, 3, 50])
    if r.random() < 0.1:
        p["growth"]["growth_spin"] = "omega"
    p["gravity"] = r.random() < 0.5
    # primary diameters: one type, or a second type with its own dp
    p["dp"] = [DP] if r.random() < 0.7 else [DP, r.choice([0.7, 1.5]) * DP]

    # factor ladder: the bed's species (type, j), zones with reachable targets, at most
    # SPAN_MAX apart; a refinement target at most 6 steps (8 x in diameter) below the coarsest
    while True:
        j_lo = r.randint(0, 9)
        j_hi = j_lo + r.randint(0, min(6, J_MAX - j_lo))
        bed_j = sorted({j_lo, j_hi, r.randint(j_lo, j_hi)}) if r.random() < 0.5 else sorted({j_lo, j_hi})
        zones = []
        for _ in range(r.choice([1, 1, 2, 2, 3])):
            kind = r.choice(["refine", "coarsen"])
            if kind == "refine" and j_hi == 0:
                kind = "coarsen"
            if kind == "coarsen" and j_lo == J_MAX:
                kind = "refine"
            if kind == "refine":
                t = r.randint(max(0, j_lo - 3, j_hi - 6), j_hi - 1)
            else:
                t = r.randint(j_lo + 1, min(J_MAX, j_hi + 3))
            zones.append(dict(kind=kind, target_j=t))
        js = bed_j + [z["target_j"] for z in zones]
        if max(js) - min(js) <= SPAN_MAX:
            break
    species = [[r.randint(1, len(p["dp"])), j] for j in bed_j]
    species[r.randrange(len(species))][0] = 1   # LIGGGHTS needs atoms of type 1
    if len(p["dp"]) == 2 and r.random() < 0.5:   # one level in both types
        t, j = r.choice(species)
        species.append([3 - t, j])
    p["species"] = species
    j_min, j_max = min(js), max(js)
    p["ladder"] = [j_min, j_max]
    dps = [p["dp"][t - 1] for t, _ in species]
    d_min = factor(j_min) * min(dps)
    d_max = factor(j_max) * max(dps)
    d_bed = max(factor(j) * p["dp"][t - 1] for t, j in species)
    p["dt"], _ = timestep(p["law"], p["mixing"], [(dp, j) for dp in sorted(set(dps))
                                                   for j in range(j_min, j_max + 1)])
    p["skin"] = _r(0.25 * d_min, 3)

    # boundaries: periodic sides or walls on both ends; gravity needs a floor (primitive or mesh)
    if not p["gravity"] and r.random() < 0.5:
        bc = ["p", "p", "p"]   # no external force: momentum is conserved
    else:
        bc = [r.choice("pf"), r.choice("pf"), "f" if p["gravity"] else r.choice("pf")]
    p["boundary"] = " ".join(bc)
    p["floor"] = r.choice(["primitive", "mesh"]) if bc[2] == "f" else None
    if p["np"] == 2:
        p["processors"] = r.choice(["2 1 1", "1 2 1", "1 1 2", None])
    # box: room for the coarsest grain on every side, a taller box under gravity
    lx = _r(d_max * r.uniform(3.0, 6.0) * (1.3 if p["np"] == 2 else 1.0), 4)
    ly = _r(d_max * r.uniform(3.0, 6.0), 4)
    margin = [0.55 * d_bed if b == "f" else 0.0 for b in bc]

    # bed: number-weighted species, expansion through refinement within ENTITIES_MAX
    w = [r.uniform(0.2, 1.0) for _ in species]
    w = [x / sum(w) for x in w]
    ref_t = [z["target_j"] for z in zones if z["kind"] == "refine"]
    expand = sum(wi * 2.0 ** (j - min([j] + ref_t)) for wi, (t, j) in zip(w, species))
    n_bed = max(2, min(BED_MAX, int(ENTITIES_MAX / expand)))
    p["bed"] = r.choice(["pack", "pack", "singles", "pack+singles"])
    n_single = 0
    if "singles" in p["bed"]:
        n_single = min(n_bed, r.randint(2, 16))
    n_pack = max(1, r.randint(max(2, n_bed // 3), n_bed) - n_single) if "pack" in p["bed"] else 0
    vsolid = sum(wi * math.pi / 6 * (factor(j) * p["dp"][t - 1]) ** 3 for wi, (t, j) in zip(w, species))
    phi = r.uniform(0.08, 0.35)
    area = (lx - 2 * margin[0]) * (ly - 2 * margin[1])
    h_pack = max(1.2 * d_bed, n_pack * vsolid / phi / area)
    if p["gravity"]:
        lz = _r(h_pack + 2 * margin[2] + d_max * r.uniform(0.5, 2.0), 4)
    else:
        lz = _r(max(d_max * r.uniform(3.0, 6.0), h_pack + 2 * margin[2]), 4)
    p["box"] = [lx, ly, lz]
    box = p["box"]
    if n_pack > 0:
        if p["gravity"]:
            z0, z1 = margin[2], margin[2] + h_pack
        else:
            z0 = r.uniform(margin[2], lz - margin[2] - h_pack)
            z1 = z0 + h_pack
        reg = [margin[0], lx - margin[0], margin[1], ly - margin[1], max(z0, margin[2]), min(z1, lz - margin[2])]
        p["pack"] = dict(n=n_pack, weights=[_r(x, 8) for x in w], region=[_r(x, 5) for x in reg],
                         seed=prime(r.randint(10000, 10 ** 7)))
    # a few single entities at random places (no overlap), with random velocities
    singles = []
    vs = r.choice([0.0, 0.05, 0.2, 0.5])
    for n in range(n_single):
        for _try in range(200):
            # the first single is of type 1: LIGGGHTS needs atoms of type 1
            t, j = r.choice([sp for sp in species if sp[0] == 1 or n > 0])
            d = factor(j) * p["dp"][t - 1]
            pos = [r.uniform(0.5 * d * 1.05, L - 0.5 * d * 1.05) if b == "f" else r.uniform(0.0, L)
                   for b, L in zip(bc, box)]
            if all(_gap(pos, s[2:5], box, bc) > 0.5 * (d + s[5]) * 1.02 for s in singles):
                singles.append([t, j] + [_r(x, 7) for x in pos] + [d] +
                               [_r(r.uniform(-vs, vs), 3) for _ in range(3)])
                break
    p["singles"] = [s[:5] + s[6:] for s in singles]   # type, j, x, y, z, vx, vy, vz
    # velocities of the bed after insertion: at rest, random (zero total momentum), a drift;
    # random spins (a surface speed)
    p["velocity"] = r.choice(["rest", "random", "drift", "random+drift"]) if n_pack else "rest"
    if bc == ["p", "p", "p"] and n_pack and p["velocity"] == "rest":
        p["velocity"] = "drift"
    if "random" in p["velocity"]:
        p["vrms"] = r.choice([0.02, 0.1, 0.3])  # per component
        p["vseed"] = prime(r.randint(10000, 10 ** 6))
    if "drift" in p["velocity"]:
        p["drift"] = [_r(r.uniform(-0.5, 0.5), 3), _r(r.uniform(-0.5, 0.5), 3),
                      0.0 if p["gravity"] else _r(r.uniform(-0.5, 0.5), 3)]
    if n_pack and r.random() < 0.3:   # one spin for the whole bed at insertion: a surface speed
        p["omega"] = [_r(r.uniform(-0.2, 0.2) / (0.5 * d_bed), 3) for _ in range(3)]

    # zones: random blocks and cylinders, crossing the box's sides at will
    for z in zones:
        if r.random() < 0.6:
            args = []
            for L in box:
                if r.random() < 0.3:
                    args += ["INF", "INF"]
                else:
                    a = r.uniform(-0.1, 0.7) * L
                    args += [_r(a, 5), _r(a + r.uniform(0.2, 0.8) * L, 5)]
            z["region"] = "block " + " ".join(str(a) for a in args)
        else:
            axis = r.randrange(3)
            c = [L for i, L in enumerate(box) if i != axis]
            lo, hi = ("INF", "INF") if r.random() < 0.4 else \
                (_r(r.uniform(-0.1, 0.5) * box[axis], 5), _r(r.uniform(0.5, 1.1) * box[axis], 5))
            z["region"] = "cylinder %s %s %s %s %s %s" % ("xyz"[axis], _r(r.uniform(0.2, 0.8) * c[0], 5),
                                                          _r(r.uniform(0.2, 0.8) * c[1], 5),
                                                          _r(r.uniform(0.15, 0.5) * min(c), 5), lo, hi)
        z["every"] = r.choice([1, 5, 10, 20, 50, 100, 250])
        if z["kind"] == "refine":
            if r.random() < 0.3:
                z["orient"] = prime(r.randint(10000, 10 ** 6))
            elif r.random() < 0.1:
                z["pattern"] = "touching"
        if z["kind"] == "coarsen" and r.random() < 0.3:
            z["search"] = r.choice([1.5, 3])
    p["zones"] = zones
    p["zones_first"] = r.random() < 0.2   # zones defined before the first run (before insertion)
    p["steps"] = r.randint(3000, 8000)
    # the run in 1 to 3 parts; between two, a zone may be removed or redefined with a new
    # target and period (the fixes' set-up at each run start)
    cuts = sorted(r.sample(range(500, p["steps"] - 500), r.choice([0, 0, 1, 2])))
    p["parts"] = []
    for a, b in zip([0] + cuts, cuts + [p["steps"]]):
        change = None
        if a > 0 and r.random() < 0.6:
            n = r.randrange(len(zones))
            if r.random() < 0.5:
                change = ["unfix", n]
            else:
                z = zones[n]
                t = (r.randint(max(min(ref_t), z["target_j"] - 2), z["target_j"]) if z["kind"] == "refine"
                     else r.randint(z["target_j"], j_max))
                change = ["refix", n, t, r.choice([1, 10, 100])]
        p["parts"].append([b - a, change])
    if r.random() < 0.2:   # a restart after one of the parts, the rest run from it
        if len(p["parts"]) == 1:
            h = r.randint(500, p["steps"] - 500)
            p["parts"] = [[h, None], [p["steps"] - h, None]]
        p["restart"] = r.randrange(len(p["parts"]) - 1)
    p["map"] = r.choice(["array", "array", "hash"])
    p["neigh_every"] = r.choice([1, 1, 1, 1, 5])
    return p


def prime(n):
    """the smallest prime >= n (LIGGGHTS' random seeds must be primes above 10000)"""
    n = max(n, 10007)
    while any(n % q == 0 for q in range(2, int(math.sqrt(n)) + 1)):
        n += 1
    return n


def _gap(a, b, box, bc):
    d2 = 0.0
    for i in range(3):
        x = a[i] - b[i]
        if bc[i] == "p":
            x -= box[i] * round(x / box[i])
        d2 += x * x
    return math.sqrt(d2)


def kinds(p):
    """the scene's kinds for the summary, as 'group: value'"""
    zk = sorted({z["kind"] for z in p["zones"]})
    k = ["processes: %d" % p["np"], "law: " + p["law"], "mixing: " + p["mixing"],
         "growth rule: %s %g" % (p["rule"], p["threshold"]), "bed: " + p["bed"],
         "gravity: %s" % ("yes" if p["gravity"] else "no"), "boundary: " + p["boundary"],
         "floor: %s" % (p["floor"] or "none"), "zones: %d %s" % (len(p["zones"]), "+".join(zk)),
         "velocity: " + p["velocity"], "atom types: %d" % len(p["dp"]),
         "ladder span (log2 of the l^3 ratio): %d" % (p["ladder"][1] - p["ladder"][0]),
         "run parts: %d" % len(p["parts"]), "atom map: " + p["map"],
         "neighbour check: every %d" % p["neigh_every"]]
    if p["np"] == 2:
        k.append("processors: %s" % (p.get("processors") or "auto"))
    k += ["growth option: %s" % key for key in sorted(p["growth"])]
    if "omega" in p:
        k.append("other: bed inserted spinning")
    if p["zones_first"]:
        k.append("other: zones before insertion")
    if p.get("restart") is not None:
        k.append("other: restart")
    k += ["between parts: zone %s" % c[0] for _, c in p["parts"] if c]
    for z in p["zones"]:
        k.append("zone shape: %s %s" % (z["kind"], z["region"].split()[0]))
        for key in ("orient", "pattern", "search"):
            if key in z:
                k.append("zone option: %s %s" % (z["kind"], key))
    return sorted(set(k))


def momentum_conserved(p):
    return not p["gravity"] and p["boundary"] == "p p p"


# ---------------------------------------------------------------- the input script

def _replace(s, old, new):
    if old not in s:
        raise AssertionError("base() changed: %r not found" % old)
    return s.replace(old, new, 1)


def setup(p, restart=False):
    """the simulation set-up: base() with the scene's choices, and the side walls; after a
    restart, the same without the box (read from the restart file)"""
    lx, ly, lz = p["box"]
    bc = p["boundary"].split()
    s = base(lx=lx, ly=ly, lz=lz, boundary=p["boundary"], law=p["law"], growth=p["threshold"], gravity=p["gravity"],
             floor=p["floor"] == "primitive", lid=bc[2] == "f", dt=p["dt"], skin=p["skin"],
             mesh_floor=p["floor"] == "mesh", growth_steps=p["growth"].get("growth_steps", 1), rule=p["rule"])
    s = _replace(s, "atom_modify   map array", "atom_modify   map %s" % p["map"])
    if p["neigh_every"] > 1:   # growth then waits for the builds (a documented warning)
        s = _replace(s, "neigh_modify  delay 0", "neigh_modify  delay 0 every %d check yes" % p["neigh_every"])
    s = _replace(s, "mcg/factor dp %s " % DP, "mcg/factor dp %s " % " ".join("%.12g" % d for d in p["dp"]))
    opts = "".join(" %s %s" % (key, v) for key, v in sorted(p["growth"].items()) if key != "growth_steps")
    s = _replace(s, " lost error", opts + " lost error")
    s = _replace(s, "scaling %s\npair_coeff" % p["law"], "scaling %s mixing %s\npair_coeff" % (p["law"], p["mixing"]))
    # one pair/gran/local per pair style: ids and overlap
    s = _replace(s, "compute pl all pair/gran/local delta", "compute pl all pair/gran/local id delta")
    s = _replace(s, "reduce max c_pl[1]", "reduce max c_pl[4]")
    procs = "processors %s\n" % p["processors"] if p.get("processors") else ""
    if restart:
        s = "atom_style    granular\natom_modify   map %s\ncommunicate   single vel yes\nnewton        off\n%s" \
            "read_restart  mid.restart\n" % (p["map"], procs) + s.split("create_box    2 domain\n", 1)[1]
    else:
        s = _replace(s, "region        domain", procs + "region        domain")
    wall = "model hooke/cg tangential history/cg"
    for i, (b, L) in enumerate(zip(bc[:2], (lx, ly))):
        if b == "f":
            for side, x in (("lo", 0.0), ("hi", L)):
                s += "fix w%s%s all wall/gran %s primitive type 2 %splane %.12g scaling %s\n" % (
                    "xy"[i], side, wall, "xy"[i], x, p["law"])
    return s


def zone(p, n, target_j=None, every=None, region=True):
    z = p["zones"][n]
    s = "region z%d %s units box\n" % (n, z["region"]) if region else ""
    opts = ""
    if "orient" in z:
        opts = " orient random seed %d" % z["orient"]
    if "pattern" in z:
        opts = " pattern %s" % z["pattern"]
    if "search" in z:
        opts = " search %g" % z["search"]
    return s + "fix z%d all mcg/%s region z%d target %.15g every %d%s\n" % (
        n, z["kind"], n, factor(z["target_j"] if target_j is None else target_j), every or z["every"], opts)


def tracking(p, part):
    """the tracked state: every 50 steps (track.txt), every step (overlap.txt), the contacts and
    radii every SAMPLE steps (contacts_<part>.txt, radii_<part>.txt)"""
    bc = p["boundary"].split()
    s = """variable mass equal mass(all)
variable pabs atom mass*sqrt(vx*vx+vy*vy+vz*vz)
compute pabs all reduce sum v_pabs
variable pabst equal c_pabs
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
compute vmax all reduce max v_speed
variable vmax equal c_vmax
compute fmin all reduce min f_cgFactor
compute fmax all reduce max f_cgFactor
variable fmin equal c_fmin
variable fmax equal c_fmax
variable kin equal ke
variable xlo equal bound(all,xmin)
variable xhi equal bound(all,xmax)
variable ylo equal bound(all,ymin)
variable yhi equal bound(all,ymax)
variable zlo equal bound(all,zmin)
variable zhi equal bound(all,zmax)
variable st equal step
variable n equal f_cg[1]
variable rep equal f_cg[2]
variable dmaxv equal c_dmax
variable pot equal v_pe
""" + "".join("variable bud%d equal %s\n" % (k, x) for k, x in enumerate(BUDGET.split()))
    # overlap with each wall, a fraction of the entity's current diameter
    wov = []
    for i, b in enumerate(bc):
        if b == "f":
            c, L = "xyz"[i], p["box"][i]
            s += "variable wo%slo atom (r-%s)/(2*r)\nvariable wo%shi atom (r-(%.12g-%s))/(2*r)\n" % (c, c, c, L, c)
            wov += ["v_wo%slo" % c, "v_wo%shi" % c]
    if wov:
        s += "compute wov all reduce max %s\n" % " ".join(wov)
        s += "".join("variable wov%d equal c_wov[%d]\n" % (i + 1, i + 1) for i in range(len(wov)))
    s += "thermo_style custom step atoms ke c_rke v_etot c_pabs c_vmax c_fmin c_fmax f_cg[1] f_cg[2] f_cg[6]\n"
    s += "thermo 500\n"
    # fix print writes 15 digits (fix ave/time 6)
    track = ["mass", "n", "rep", "px", "py", "pz", "pabst", "kin", "etot", "vmax", "fmin", "fmax",
             "xlo", "xhi", "ylo", "yhi", "zlo", "zhi"] + ["bud%d" % k for k in range(len(BUDGET.split()))]
    mode = "append" if part else "file"
    s += 'fix trk all print 50 "${st} %s" %s track.txt screen no\n' % (" ".join("${%s}" % v for v in track), mode)
    s += 'fix ovl all print 1 "${st} ${dmaxv} ${vmax}%s" %s overlap.txt screen no\n' % (
        "".join(" ${wov%d}" % (i + 1) for i in range(len(wov))), mode)
    s += "dump dl all local %d contacts_%d.txt c_pl[1] c_pl[2] c_pl[4]\n" % (SAMPLE, part)
    s += "dump da all custom %d radii_%d.txt id radius\n" % (SAMPLE, part)
    return s


# the counters a restart keeps: entities, represented, shrunk, refinements, coarsenings, growth work
# and the level-change audit (f_cg[11] to f_cg[17])
COUNTERS = 'print "MCG {tag} $(count(all)) $(f_cg[2]) $(f_cg[6]) $(f_cg[7]) $(f_cg[8]) $(f_cg[10]) $(mass(all)) ' \
           '$(f_cg[11]) $(f_cg[12]) $(f_cg[13]) $(f_cg[14]) $(f_cg[15]) $(f_cg[16]) $(f_cg[17])"\n'


def templates(p):
    """the bed's particle templates and their (number-based) distribution"""
    s = "".join("fix pts%d all particletemplate/sphere %d atom_type %d density constant %g radius constant %.15g\n" % (
        n, [15485863, 15485867, 49979687, 49979693][n], t, RHO, factor(j) * p["dp"][t - 1] / 2)
        for n, (t, j) in enumerate(p["species"]))
    return s + "fix pdd all particledistribution/discrete/numberbased 67867967 %d %s\n" % (
        len(p["species"]), " ".join("pts%d %g" % (n, wt) for n, wt in enumerate(p["pack"]["weights"])))


def script(p):
    """the input scripts of the scene (two with a restart between them) and the files they read"""
    s = setup(p)
    zones = "".join(zone(p, n) for n in range(len(p["zones"])))
    for i, (t, j, x, y, z, vx, vy, vz) in enumerate(p["singles"]):
        s += _replace(single(i + 1, x, y, z, factor(j) * p["dp"][t - 1], vx, vy, vz),
                      "create_atoms 1 single", "create_atoms %d single" % t)
    if "pack" in p:
        pk = p["pack"]
        s += templates(p)
        s += "region fillr block %s units box\n" % " ".join("%.12g" % x for x in pk["region"])
        s += "fix ins all insert/pack seed %d distributiontemplate pdd%s insert_every once overlapcheck yes " \
             "particles_in_region %d region fillr\n" % (
                 pk["seed"], " omega constant %g %g %g" % tuple(p["omega"]) if "omega" in p else "", pk["n"])
    if p["zones_first"]:
        s += zones
    s += "run 1\n"
    if "random" in p["velocity"]:
        # each component normal with sigma vrms, zero total momentum
        s += "".join("variable rv%s atom normal(0,%g,%d)\n" % (c, p["vrms"], p["vseed"] + 2 * n)
                     for n, c in enumerate("xyz"))
        s += "velocity all set v_rvx v_rvy v_rvz units box\nvelocity all zero linear\n"
    if "drift" in p["velocity"]:
        s += "velocity all set %g %g %g sum yes units box\n" % tuple(p["drift"])
    if not p["zones_first"]:
        s += zones
    s += tracking(p, 0)
    s += 'run 0 post no\nprint "MCG before $(count(all)) $(mass(all)) $(f_cg[2]) $(v_px) $(v_py) $(v_pz) $(c_pabs)"\n'
    s += 'print "MCG e0 $(v_etot) $(v_pe) %s"\n' % " ".join("$(%s)" % x for x in BUDGET.split()[:-1])
    scripts = []
    active = {n: [z["target_j"], z["every"]] for n, z in enumerate(p["zones"])}
    for k, (steps, change) in enumerate(p["parts"]):
        if change and change[1] in active:
            if change[0] == "unfix":
                s += "unfix z%d\n" % change[1]
                del active[change[1]]
            else:
                _, n, t, every = change
                active[n] = [t, every]
                s += "unfix z%d\n" % n + zone(p, n, t, every, region=False)
        s += "run %d\n" % steps
        if p.get("restart") == k:
            # write a restart, and go on in a second input script from it: the same set-up, the
            # zones as they are now, the tracking appended
            s += "undump dl\nundump da\n" + COUNTERS.format(tag="mid") + "write_restart mid.restart\n"
            scripts.append(s)
            s = setup(p, restart=True) + "".join(zone(p, n, t, e) for n, (t, e) in sorted(active.items()))
            if "pack" in p:   # as before the restart (LIGGGHTS counts the templates' types as present)
                s += templates(p)
            s += tracking(p, k + 1) + "run 0 post no\n" + COUNTERS.format(tag="resumed")
    s += "undump dl\nundump da\n"
    # each entity's diameter against its regular one l dp(type): never larger, shrunk ones counted
    dpv = "+".join("(type==%d)*%.12g" % (t + 1, d) for t, d in enumerate(p["dp"]))
    s += "variable rreg atom 2*r/(f_cgFactor*(%s))\nvariable rshr atom 2*r<(1-1e-9)*f_cgFactor*(%s)\n" % (dpv, dpv)
    s += "compute rregmax all reduce max v_rreg\ncompute rregmin all reduce min v_rreg\n" \
         "compute rshr all reduce sum v_rshr\n"
    # each entity's mass against the regular mass of its factor, rho pi/6 (l dp)^3
    s += "variable mreg atom mass/(%.15g*(f_cgFactor*(%s))^3)\n" % (RHO * math.pi / 6, dpv)
    s += "compute mregmax all reduce max v_mreg\ncompute mregmin all reduce min v_mreg\n"
    s += "thermo_style custom step atoms c_pabs c_rregmax c_rregmin c_rshr c_mregmax c_mregmin\n"
    s += ('run 0 post no\nprint "MCG after $(count(all)) $(mass(all)) $(f_cg[2]) $(v_px) $(v_py) $(v_pz) $(c_pabs) '
          '$(f_cg[6]) $(f_cg[7]) $(f_cg[8]) $(f_cg[3]) $(c_rregmax) $(c_rregmin) $(c_rshr) '
          '$(c_mregmax) $(c_mregmin)"\n')
    s += 'print "MCG levels ' + " ".join("$(f_cg[%d][1]) $(f_cg[%d][2])" % (k, k) for k in range(1, 17)) + '"\n'
    scripts.append(s)
    files = {"floor.stl": floor_stl(p["box"][0], p["box"][1])} if p["floor"] == "mesh" else None
    return scripts, files


# ---------------------------------------------------------------- the checks

def _finite(x):
    return not (math.isnan(x) or math.isinf(x))


def contact_overlaps(wd, part=0):
    """largest overlap / smaller current diameter over the sampled contacts: (ratio, where)"""
    radii = {}
    step, mode = None, None
    with open(os.path.join(wd, "radii_%d.txt" % part)) as f:
        for line in f:
            if line.startswith("ITEM: TIMESTEP"):
                mode = "step"
            elif line.startswith("ITEM: ATOMS"):
                mode = "atoms"
                radii[step] = {}
            elif line.startswith("ITEM:"):
                mode = None
            elif mode == "step":
                step, mode = int(line), None
            elif mode == "atoms":
                a = line.split()
                radii[step][int(a[0])] = float(a[1])
    worst, where = 0.0, None
    with open(os.path.join(wd, "contacts_%d.txt" % part)) as f:
        for line in f:
            if line.startswith("ITEM: TIMESTEP"):
                mode = "step"
            elif line.startswith("ITEM: ENTRIES"):
                mode = "pairs"
            elif line.startswith("ITEM:"):
                mode = None
            elif mode == "step":
                step, mode = int(line), None
            elif mode == "pairs":
                a = line.split()
                i, j, delta = int(float(a[0])), int(float(a[1])), float(a[2])
                if not _finite(delta):
                    return float("nan"), "step %d, entities %d %d: overlap %r" % (step, i, j, delta)
                if delta <= 0.0:
                    continue
                rad = radii.get(step, {})
                if i not in rad or j not in rad:
                    return float("nan"), "step %d: a contact of entities %d %d, not both in the dump" % (step, i, j)
                q = delta / (2.0 * min(rad[i], rad[j]))
                if q > worst:
                    worst, where = q, "step %d, entities %d %d (radii %.4g %.4g m): overlap %.4g m" % (
                        step, i, j, rad[i], rad[j], delta)
    return worst, where


def check(p, out, wd):
    """the failures of a finished scene (empty: passed)"""
    fail = []
    b = H.marked(out, "before")
    a = H.marked(out, "after")
    n0, m0, rep0, p0, pabs0 = b[0], b[1], b[2], b[3:6], b[6]
    n1, m1, rep1, p1, pabs1, shrunk, nref, ncoa, nlev = a[0], a[1], a[2], a[3:6], a[6], a[7], a[8], a[9], a[10]
    size_max, size_min, nshr, mreg_max, mreg_min = a[11], a[12], a[13], a[14], a[15]
    tr = H.read_table(os.path.join(wd, "track.txt"))
    ov = H.read_table(os.path.join(wd, "overlap.txt"))
    # finite state: thermo output, the state lines, every tracked value
    for line in out.splitlines():
        low = line.lower()
        if ("nan" in low.split() or "-nan" in low.split() or "inf" in low.split()) and not line.startswith("WARNING"):
            fail.append("non-finite value in the output: %s" % line.strip())
            break
    if not all(_finite(x) for x in b + a) or not all(_finite(x) for row in tr + ov for x in row):
        fail.append("non-finite value in the tracked state")
    if n0 <= 0:
        fail.append("no entity inserted")
    # mass and represented primary particles, at every sample and at the end
    end = [p["steps"], m1, n1, rep1] + list(p1)
    dmass = max(abs(row[1] - m0) / m0 for row in tr + [end])
    if dmass > REL:
        row = max(tr + [end], key=lambda row: abs(row[1] - m0))
        fail.append("mass changed by %.3g (relative) at step %d: %.17g -> %.17g" % (dmass, row[0], m0, row[1]))
    for row in tr + [end]:
        if row[3] != rep0:
            fail.append("represented primary particles changed at step %d: %.17g -> %.17g" % (row[0], rep0, row[3]))
            break
    # momentum: exact to the round-off of sum m|v| without external forces
    dmom = None
    if momentum_conserved(p):
        scale = max([pabs0, pabs1] + [row[7] for row in tr] + [m0 * V_FLOOR])
        dmom = max(max(abs(row[4 + c] - p0[c]) for c in range(3)) for row in tr + [end]) / scale
        if dmom > REL:
            row = max(tr + [end], key=lambda row: max(abs(row[4 + c] - p0[c]) for c in range(3)))
            fail.append("momentum changed by %.3g of sum m|v| at step %d: %s -> %s" % (dmom, row[0], p0, row[4:7]))
    # entity centres inside the box on the walled sides
    bc = p["boundary"].split()
    for row in tr:
        for c in range(3):
            if bc[c] == "f" and not (0.0 <= row[13 + 2 * c] and row[14 + 2 * c] <= p["box"][c]):
                fail.append("an entity centre beyond a %s wall at step %d: [%g, %g]" % (
                    "xyz"[c], row[0], row[13 + 2 * c], row[14 + 2 * c]))
                break
    # factors on the ladder: every level present, and the per-atom extremes
    lev = H.marked(out, "levels")
    present = [(lev[2 * k], lev[2 * k + 1]) for k in range(len(lev) // 2) if lev[2 * k + 1] > 0]
    if sum(c for _, c in present) != n1:
        fail.append("the levels hold %d entities, %d present (more than 16 levels?)" % (sum(c for _, c in present), n1))
    for f, c in present + [(row[11], 1) for row in tr] + [(row[12], 1) for row in tr]:
        q = math.log2(f ** 3) if f > 0 else -1
        if f < 1.0 - 1e-12 or abs(q - round(q)) > 1e-6:
            fail.append("factor %.12g off the ladder (log2 l^3 = %.9g)" % (f, q))
            break
    if abs(sum(c * round(f ** 3) for f, c in present) - rep1) > 0.5:
        fail.append("represented %g != sum over levels of count x l^3" % rep1)
    lo, hi = factor(p["ladder"][0]), factor(p["ladder"][1])
    for f, _ in present:
        if f < lo * (1 - 1e-9) or f > hi * (1 + 1e-9):
            fail.append("factor %.6g outside the scene's reach [%.6g, %.6g]" % (f, lo, hi))
    # overlaps: each sampled contact against its smaller diameter, every step against the largest
    q, where = contact_overlaps(wd)
    if p.get("restart") is not None:
        q2, where2 = contact_overlaps(wd, p["restart"] + 1)
        if not q2 <= q:
            q, where = q2, where2
        # a restart keeps the state and the statistics
        mid, resumed = H.marked(out, "mid"), H.marked(out, "resumed")
        if mid[:6] != resumed[:6] or abs(mid[6] - resumed[6]) > REL * mid[6] or mid[7:] != resumed[7:]:
            fail.append("the restart changed the counters (entities, represented, shrunk, refinements, "
                        "coarsenings, growth work, mass, audit): %s -> %s" % (mid, resumed))
    # energy: the kinetic energy (translation and rotation) at every sample at most the start's
    # plus growth's work, what the level changes added and the potential energy given up since
    # (mcg_scenes.assert_energy_budget, here with the counters taken from the start)
    e = H.marked(out, "e0")
    e0, pe0, base0 = e[0], e[1], e[2:]
    worst, top, at = -1e300, e0, None
    for row in tr:
        c = row[-8:]
        budget = e0 + sum(x - x0 for x, x0 in zip(c[:6], base0[:6])) + (
            (G * (c[6] - base0[6]) + pe0 - c[7]) if p["gravity"] else 0.0)
        top = max(top, budget)
        if row[9] - budget > worst:
            worst, at = row[9] - budget, row[0]
    if tr and not worst <= ENERGY_TOL * top:
        fail.append("kinetic energy %.4g J above its budget at step %d (budget up to %.4g J)" % (worst, at, top))
    # the peak overlap of a linear contact grows with the approach speed: up to V_SANE the bound
    # is OVERLAP_MAX, beyond it grows in proportion (the threshold rule's piston, see the top)
    vmax = max([row[2] for row in ov] + [row[10] for row in tr] + [0.0])
    bound = OVERLAP_MAX * max(1.0, vmax / V_SANE)
    if not q <= bound:
        fail.append("overlap %.3g of the smaller diameter (bound %.3g at speeds up to %.3g m/s): %s" % (
            q, bound, vmax, where))
    dmax_all = max([row[1] for row in ov] + [0.0])
    if not dmax_all <= bound * hi * max(p["dp"]):
        fail.append("overlap %.4g m at some step, beyond %.3g of the largest diameter" % (dmax_all, bound))
    wmax = max([max(row[3:]) for row in ov if len(row) > 3] + [0.0])
    if not wmax <= bound:
        fail.append("wall overlap %.3g of the entity's diameter (bound %.3g at speeds up to %.3g m/s)" % (
            wmax, bound, vmax))
    # sizes: no entity above its regular diameter l dp, the shrunk ones are those counted
    if not (size_max <= 1 + 1e-9 and size_min > 0.0):
        fail.append("diameter / regular diameter in [%.12g, %.12g]" % (size_min, size_max))
    if not (abs(mreg_max - 1) <= 1e-9 and abs(mreg_min - 1) <= 1e-9):
        fail.append("an entity's mass is not the regular mass of its factor: mass / (rho pi/6 (l dp)^3) "
                    "in [%.12g, %.12g]" % (mreg_min, mreg_max))
    if nshr != shrunk:
        fail.append("%d entities below their regular size, f_cg[6] counts %d" % (nshr, shrunk))
    # the time step is below the plugin's warning level (the generator's rule holds)
    if "exceeds" in out:
        fail.append("time step warning: " + [l for l in out.splitlines() if "exceeds" in l][0].strip())
    stats = dict(n0=n0, n1=n1, nref=nref, ncoa=ncoa, shrunk=shrunk, levels=len(present), dmass=dmass, dmom=dmom,
                 vmax=vmax, energy=(worst / top) if tr and top > 0 else None,
                 overlap=q, wall_overlap=wmax)
    return fail, stats


def run_scene(seed, k, keep=False):
    """(parameters, failures, stats, seconds); the folder is kept when the scene failed"""
    p = scene(seed, k)
    scripts, files = script(p)
    wd = tempfile.mkdtemp(prefix="mcgfuzz-")
    t0 = time.time()
    out = ""
    try:
        for n, s in enumerate(scripts):
            if n:   # keep the first part's input and log beside the second's
                for f in ("in.test", "log.liggghts"):
                    os.rename(os.path.join(wd, f), os.path.join(wd, "%s.%d" % (f, n - 1)))
            out += H.run(s, nprocs=p["np"], workdir=wd, files=files, timeout=600)[1]
        fail, stats = check(p, out, wd)
    except H.RunError as e:
        fail, stats = ["the run failed:\n" + e.output[-3000:]], {}
    except Exception as e:  # a missing output file, an unparsable line
        fail, stats = ["%s: %s" % (type(e).__name__, e)], {}
    dt = time.time() - t0
    if not fail and not keep:
        shutil.rmtree(wd, ignore_errors=True)
    stats["folder"] = wd
    return p, fail, stats, dt


def brief(stats):
    return " ".join("%s %s" % (x, ("%.3g" % v) if isinstance(v, float) else v)
                    for x, v in stats.items() if x != "folder")


def describe(p):
    return json.dumps(p, separators=(",", ":"))


def selection():
    seed = int(os.environ.get("MCG_FUZZ_SEED", DEFAULT_SEED))
    only = os.environ.get("MCG_FUZZ_ONLY")
    if only:
        return seed, [int(x) for x in only.split(",") if x.strip()]
    return seed, list(range(int(os.environ.get("MCG_FUZZ_SCENES", DEFAULT_SCENES))))


class Fuzz(unittest.TestCase):
    def test_random_scenes(self):
        seed, ks = selection()
        keep = bool(os.environ.get("MCG_FUZZ_KEEP"))
        t0 = time.time()
        for k in ks:
            with self.subTest(scene=k, seed=seed):
                p, fail, stats, dt = run_scene(seed, k, keep)
                sys.stderr.write("scene %d of seed %d: %.1f s, %s\n" % (k, seed, dt, brief(stats)))
                if fail:
                    self.fail("scene %d of seed %d: %s\n  reproduce: MCG_FUZZ_SEED=%d MCG_FUZZ_ONLY=%d MCG_FUZZ_KEEP=1 "
                              "python3 -m unittest -v test_fuzz\n  folder: %s\n  %s" % (
                                  k, seed, describe(p), seed, k, stats.get("folder"), "\n  ".join(fail)))
        sys.stderr.write("%d scenes of seed %d in %.1f s\n" % (len(ks), seed, time.time() - t0))


# --- the long setting: scripts/bench/fuzz.py runs `test_fuzz.py --long ARGS` here ---

LONG_DOC = """The fuzz test's long setting: many scenes of this generator with the same checks, and a
summary: scenes run and passed, per kind.

    scripts/bench/fuzz.py [--seed S] [--scenes N] [--first K] [--keep]

Scene k of seed S is the same scene here and in the test (MCG_FUZZ_SEED=S MCG_FUZZ_ONLY=k).
The binary is $LIGGGHTS_BIN or build/liggghts. Exit status 1 when a scene failed.
"""


def happened(stats):
    """what the zones did in the scene"""
    out = []
    if stats.get("nref", 0) > 0:
        out.append("happened: refinement")
    if stats.get("ncoa", 0) > 0:
        out.append("happened: coarsening")
    if stats.get("shrunk", 0) > 0:
        out.append("happened: still growing at the end")
    if stats.get("dmom") is not None:
        out.append("happened: momentum checked")
    if stats.get("vmax", 0.0) > V_SANE:
        out.append("happened: speeds above %g m/s" % V_SANE)
    return out


def main_long(argv):
    """the long setting (scripts/bench/fuzz.py): many scenes, a summary per kind"""
    ap = argparse.ArgumentParser(prog="scripts/bench/fuzz.py", description=LONG_DOC,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=DEFAULT_SEED)
    ap.add_argument("--scenes", type=int, default=200)
    ap.add_argument("--first", type=int, default=0, help="index of the first scene")
    ap.add_argument("--keep", action="store_true", help="keep every scene's folder")
    a = ap.parse_args(argv)

    print("fuzz: seed %d, scenes %d..%d, revision %s, %s" % (
        a.seed, a.first, a.first + a.scenes - 1, git_revision(), machine()))
    sys.stdout.flush()
    per_kind = collections.OrderedDict()
    failed, t0, slowest = [], time.time(), (0.0, None)
    for k in range(a.first, a.first + a.scenes):
        p, fail, stats, dt = run_scene(a.seed, k, a.keep)
        slowest = max(slowest, (dt, k))
        ok = not fail
        print("scene %d: %s %.1f s  %s" % (k, "ok  " if ok else "FAIL", dt, brief(stats)))
        if not ok:
            failed.append((k, p, fail, stats.get("folder")))
            for line in fail:
                print("    " + line.replace("\n", "\n    "))
        sys.stdout.flush()
        for kind in kinds(p) + happened(stats):
            run, passed = per_kind.get(kind, (0, 0))
            per_kind[kind] = (run + 1, passed + ok)
    wall = time.time() - t0
    n = a.scenes
    print("\nsummary: %d scenes run, %d passed, %d failed, wall %.0f s (mean %.2f s, slowest %.1f s: scene %d)"
          % (n, n - len(failed), len(failed), wall, wall / max(n, 1), slowest[0], slowest[1]))
    # per kind, grouped: value run/passed
    groups = collections.OrderedDict()
    for kind in sorted(per_kind):
        g, v = kind.split(": ", 1)
        groups.setdefault(g, []).append("%s %d/%d" % (v, per_kind[kind][0], per_kind[kind][1]))
    print("\n| kind | scenes run/passed |\n|---|---|")
    for g, vs in groups.items():
        print("| %s | %s |" % (g, ", ".join(vs)))
    for k, p, fail, folder in failed:
        print("\nscene %d of seed %d FAILED (folder %s): %s\n  reproduce: cd tests/integration && MCG_FUZZ_SEED=%d "
              "MCG_FUZZ_ONLY=%d MCG_FUZZ_KEEP=1 python3 -m unittest -v test_fuzz\n  %s"
              % (k, a.seed, folder, describe(p), a.seed, k, "\n  ".join(fail)))
    return 1 if failed else 0



if __name__ == "__main__":
    if sys.argv[1:2] == ["--long"]:
        sys.exit(main_long(sys.argv[2:]))
    unittest.main(verbosity=2)
