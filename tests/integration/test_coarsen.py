"""fix mcg/coarsen: the pairwise nearest-neighbour bundling (odd counts, lone entities,
placement, any rank count, periodic images, intermediate factors)."""
import math
import os
import random
import unittest

import mcg_harness as H
from mcg_scenes import (
    MP, base, fill, STATE, state, series, BUDGET, assert_energy_budget, single, levels_of,
    LEVELS, DP, RHO)


class Pairing(unittest.TestCase):
    def test_odd_counts_and_lone_entities(self):
        # hard case 6: three entities touching in a row pair once (two merge, one waits); a far
        # lone entity and an entity alone in a second zone never change
        s = base(lx=0.03, ly=0.03, lz=0.03, boundary="f f f", gravity=False, floor=False)
        s += single(1, 0.005, 0.005, 0.005, DP) + single(2, 0.006, 0.005, 0.005, DP) + single(3, 0.007, 0.005, 0.005, DP)
        s += single(4, 0.02, 0.02, 0.02, DP) + single(5, 0.025, 0.005, 0.005, DP)
        s += """
region coa block 0 0.015 INF INF INF INF units box
region coa2 block 0.015 0.03 INF INF INF INF units box
fix c1 all mcg/coarsen region coa target 2 every 10
fix c2 all mcg/coarsen region coa2 target 2 every 10
run 2000
""" + LEVELS.format(tag="lev") + STATE.format(tag="after")
        wd, out = H.run(s)
        lev = levels_of(out, "lev")
        a = state(out, "after")
        # 1+2 -> one grain of 2^(1/3); 3 waits next to it but has another factor: no pair
        self.assertEqual(lev.get(1.0), 3)
        self.assertEqual(lev.get(round(2 ** (1 / 3), 6)), 1)
        self.assertEqual(a["ncoa"], 1)
        self.assertEqual(a["rep"], 5)

    def stream_pass(self, place):
        # 256 pairs at rest, no gravity, no contacts: in each pair the lower tag lies 1.5 d
        # above its partner (as in a rising stream, where the entity made earlier is ahead).
        # One coarsening pass bundles every pair; the mass-weighted mean height says where
        # the grains went
        lx, ly, lz = 0.064, 0.032, 0.012
        s = base(lx=lx, ly=ly, lz=lz, boundary="f f f", gravity=False, floor=False)
        tag, pts = 0, []
        for ix in range(16):
            for iy in range(8):
                for iz in range(2):
                    x, y, z = 0.002 + 0.004 * ix, 0.002 + 0.004 * iy, 0.003 + 0.005 * iz
                    pts += [(x, y, z + 1.5 * DP), (x, y, z)]  # the upper one first: the lower tag
        s += "".join(single(i + 1, *q, DP) for i, q in enumerate(pts))
        s += 'run 1\nprint "MCG before $(xcm(all,z)) $(count(all))"\n'
        s += """region all2 block INF INF INF INF INF INF units box
fix coarse all mcg/coarsen region all2 target 2 every 10 place %s
run 10
print "MCG after $(xcm(all,z)) $(count(all))"
""" % place
        _, out = H.run(s)
        b, a = H.marked(out, "before"), H.marked(out, "after")
        self.assertEqual(a[1], b[1] / 2, "every pair must bundle in the one pass")
        return b[1] / 2, (a[0] - b[0]) / (1.5 * DP)  # pairs; shift of the mean in pair distances

    def test_bundled_grains_do_not_move_mass_downstream(self):
        # always at the lower-tag partner (the earlier rule): every pair's mass moves up by
        # half the pair's distance; the default draws the partner per pair: the shift's mean
        # is zero within its scatter, 1 / (2 sqrt(pairs)) pair distances
        n, shift_low = self.stream_pass("lower_tag")
        self.assertAlmostEqual(shift_low, 0.5, delta=1e-6)
        n, shift = self.stream_pass("random")
        self.assertLess(abs(shift), 3 * 0.5 / math.sqrt(n), "bundling moved mass along the stream")

    def bed_one_pass(self, np_):
        # a loose bed at rest (no gravity, no contacts: positions the same on any rank count),
        # periodic in x and y, and one coarsening pass over the whole box, which spans the
        # rank boundaries and the periodic ones
        lx, ly, lz = 0.02, 0.01, 0.01
        s = base(lx=lx, ly=ly, lz=lz, boundary="p p f", gravity=False, floor=True, lid=True)
        if np_ > 1:
            s = s.replace("region        domain", "processors %d 1 1\nregion        domain" % np_, 1)
        # the same atoms with the same IDs on any rank count (insert/pack inserts per rank)
        rng = random.Random(3)
        pts = []
        while len(pts) < 300:
            q = (rng.uniform(0, lx), rng.uniform(0, ly), rng.uniform(0.0006, lz - 0.0006))
            if all(sum(min(abs(q[d] - p[d]), (lx, ly, 1e9)[d] - abs(q[d] - p[d])) ** 2 for d in range(3)) > (1.05 * DP) ** 2
                   for p in pts):
                pts.append(q)
        s += "".join(single(i + 1, *q, DP) for i, q in enumerate(pts))
        s += "run 1\n" + STATE.format(tag="before") + """
region all2 block INF INF INF INF INF INF units box
fix coarse all mcg/coarsen region all2 target 2 every 10
run 10
""" + STATE.format(tag="after")
        _, out = H.run(s, nprocs=np_)
        return state(out, "before"), state(out, "after")

    def test_same_pairs_on_any_rank_count(self):
        b1, a1 = self.bed_one_pass(1)
        self.assertGreater(a1["ncoa"], 0.2 * b1["n"], "the pass made too few pairs to compare")
        for np_ in (2, 3):
            with self.subTest(np=np_):
                b, a = self.bed_one_pass(np_)
                self.assertEqual(b["n"], b1["n"])
                self.assertEqual(a["ncoa"], a1["ncoa"])
                self.assertEqual(a["n"], a1["n"])
                self.assertEqual(a["rep"], b["rep"])
                self.assertLessEqual(abs(a["mass"] - b["mass"]), 1e-14 * b["mass"])
                for k in range(2):  # at rest, walls only in z: zero before and after along x and y
                    self.assertLess(abs(a["p"][k]), 1e-15 * b["mass"])

    def test_pair_across_the_periodic_boundary_and_ranks(self):
        # two entities 1.1 mm apart through the periodic x boundary (18.9 mm inside the box),
        # moving: on one rank or on two (each on its own), they make one grain with their
        # momentum
        s0 = base(lx=0.02, ly=0.01, lz=0.01, boundary="p p f", gravity=False, floor=False)
        s0 += single(1, 0.0005, 0.005, 0.005, DP, vx=0.1) + single(2, 0.0194, 0.005, 0.005, DP, vy=0.2)
        s0 += "run 1\n" + STATE.format(tag="before") + """
region all2 block INF INF INF INF INF INF units box
fix coarse all mcg/coarsen region all2 target 2 every 10
run 20
""" + STATE.format(tag="after")
        for np_ in (1, 2):
            with self.subTest(np=np_):
                s = s0 if np_ == 1 else s0.replace("region        domain", "processors 2 1 1\nregion        domain", 1)
                _, out = H.run(s, nprocs=np_)
                b, a = state(out, "before"), state(out, "after")
                self.assertEqual(a["ncoa"], 1)
                self.assertEqual(a["n"], 1)
                self.assertEqual(a["rep"], 2)
                for k in range(3):
                    self.assertAlmostEqual(a["p"][k], b["p"][k], delta=1e-15 * MP)

    def test_factors_made_in_the_same_step_do_not_pair(self):
        # two coarsening zones checked at the same step: the first makes grains of factors the
        # run has not seen yet (1 -> 2^(1/3), 2^(2/3) -> 2); the second must not pair them with
        # each other (they differ in factor), whether or not they are known levels yet
        s = base(lx=0.02, ly=0.02, lz=0.02, boundary="p p p", gravity=False, floor=False, growth=0.001)
        s += single(1, 0.0100, 0.010, 0.010, DP) + single(2, 0.0112, 0.010, 0.010, DP)
        s += single(3, 0.0100, 0.0125, 0.010, 2 ** (2 / 3) * DP) + single(4, 0.01175, 0.0125, 0.010, 2 ** (2 / 3) * DP)
        s += """
region all2 block INF INF INF INF INF INF units box
fix c1 all mcg/coarsen region all2 target {t} every 10
fix c2 all mcg/coarsen region all2 target {t} every 10
run 12
variable mr atom mass/({rho}*PI/6*(f_cgFactor*{dp})^3)
compute mrmin all reduce min v_mr
compute mrmax all reduce max v_mr
fix mr all ave/time 1 1 1 c_mrmin c_mrmax file mr.txt
""".format(t=4 ** (2 / 3), rho=RHO, dp=DP) + LEVELS.format(tag="lev") + STATE.format(tag="after")
        wd, out = H.run(s)
        a = state(out, "after")
        self.assertEqual(a["rep"], 1 + 1 + 4 + 4)
        self.assertEqual(levels_of(out, "lev"), {round(2 ** (1 / 3), 6): 1, 2.0: 1})
        mr = H.read_table(os.path.join(wd, "mr.txt"))[-1]
        self.assertAlmostEqual(mr[1], 1.0, delta=1e-9)  # every mass the regular mass of its factor
        self.assertAlmostEqual(mr[2], 1.0, delta=1e-9)

    def test_intermediate_factors_mixed_contacts(self):
        # hard case 5: coarsening a settled bed to 2^(2/3) leaves 1, 2^(1/3), 2^(2/3) in contact;
        # refining grains of factor 2^(5/3) (n = 32) to 1 goes through 8 x n = 4, then 4 x n = 1
        s = base(lz=0.02, growth=0.015) + fill(0.001, 0.3, 0.001, 0.019)
        s += """
run 40000
run 0 post no
print "MCG e0 $(v_etot) $(v_pe)"
region all2 block INF INF INF INF INF INF units box
fix coarse all mcg/coarsen region all2 target {t} every 200
fix track all ave/time 100 1 100 v_etot c_dmax {budget} file track.txt
run 30000
""".format(t=2 ** (2 / 3), budget=BUDGET) + LEVELS.format(tag="lev") + STATE.format(tag="after")
        wd, out = H.run(s)
        e0, pe0 = H.marked(out, "e0")
        lev = levels_of(out, "lev")
        a = state(out, "after")
        self.assertTrue(round(2 ** (2 / 3), 6) in lev and len(lev) >= 2, "levels %s" % lev)
        self.assertEqual(sum(n * round(l ** 3) for l, n in lev.items()), a["rep"])
        tr = series(os.path.join(wd, "track.txt"))
        # relax rule at the cap 1.5 %: the cap plus the bed's weight
        self.assertLess(max(r[2] for r in tr) / DP, 0.015 + 0.01)
        assert_energy_budget(self, tr, 1, e0, pe0)

        l5 = 2 ** (5 / 3)
        s = base(lx=0.03, ly=0.03, lz=0.03, boundary="p p p", gravity=False, floor=False)
        s += single(1, 0.01, 0.01, 0.01, l5 * DP) + single(2, 0.02, 0.02, 0.02, l5 * DP)
        s += """
region all2 block INF INF INF INF INF INF units box
fix fine all mcg/refine region all2 target 1 every 20
run 3000
""" + LEVELS.format(tag="lev") + STATE.format(tag="after")
        wd, out = H.run(s)
        lev = levels_of(out, "lev")
        a = state(out, "after")
        self.assertEqual(lev, {1.0: 64})
        self.assertEqual(a["nref"], 2 + 16)
        self.assertEqual(a["rep"], 64)
