"""Growth of shrunk entities (fix mcg/factor's growth rule): the relax rule's rate whatever the
neighbour builds, and growers never outgrowing the neighbour lists built at their regular radii."""
import math
import os
import unittest

import mcg_harness as H
from mcg_scenes import DP, KN, MP, REFINE_ALL, base, single, state


class GrowthRate(unittest.TestCase):
    """The relax rule grows a grower in contact at its stated rate, f x d_regular per collision
    time, however often the neighbour lists are rebuilt (each build brings a growth look
    forward; it must not add growth)."""

    RATE, THR, GAP = 0.001, 0.1, 1.9 * DP

    def radius_slope(self, neigh):
        # a grain of l = 2 between a floor and a lid 1.9 d_p apart: its children, stacked two
        # high and held in place (no time integration: the walls cannot push them away, which
        # would open room for free growth), touch a wall at r = 0.45 d_p and must grow the last
        # 0.05 d_p in contact, at the rate (the cap, 10 %, stays far off)
        s = base(lx=0.02, ly=0.02, lz=self.GAP, boundary="f f f", growth=self.THR, gravity=False, lid=True,
                 rule="relax", rate=self.RATE)
        s += neigh + single(1, 0.01, 0.01, 0.5 * self.GAP, 2 * DP)
        s += "unfix integr\n" + REFINE_ALL
        wd, out = H.run(s)
        a = state(out, "after")
        self.assertEqual(a["n"], 8)
        self.assertEqual(a["shrunk"], 0, "children did not reach their regular size")
        tr = H.read_table(os.path.join(wd, "track.txt"))
        # the smallest radius over time, between 0.46 and 0.49 d_p (past the free jump)
        pts = [(r[0], r[6]) for r in tr if 0.46 * DP <= r[6] <= 0.49 * DP]
        self.assertGreater(len(pts), 100)
        (s0, r0), (s1, r1) = pts[0], pts[-1]
        return (r1 - r0) / ((s1 - s0) * 3e-6)

    def test_rate_independent_of_neighbour_builds(self):
        tc = math.pi * math.sqrt(0.5 * MP / KN)  # same-level contact of the regular mass (l2, l = 1)
        expected = self.RATE * DP / tc           # radius growth per second
        for name, neigh in (("builds when needed", ""),
                            ("a build every step", "neigh_modify delay 0 every 1 check no\n")):
            with self.subTest(neighbour=name):
                slope = self.radius_slope(neigh)
                self.assertAlmostEqual(slope / expected, 1.0, delta=0.03)


class GrowthNeverOutgrowsItsLists(unittest.TestCase):
    """A grower's lists are built at its regular radius, so it never grows into a neighbour
    it does not see. The scene: a pair bundled into a grain of factor cbrt(2), born shrunk,
    that looks only at the builds (growth_every 1000), flying at V toward a grain of factor 1
    flying at V toward it, whose surface starts `gap` from the grain's full-size surface. At
    the negative gaps that grain lies within the grower's full size but beyond its shrunk
    size plus the skin. Break caught: lists built at the current radii (Growth::inflate
    leaving the radii as they are) let the grower grow into it unseen at -0.08 and -0.1 mm,
    to 3.1 and 7.5 x the bound below, and the two part with 17 and 95 x the energy they came
    with."""

    V, SKIN, THR = 0.05, 5e-5, 0.001

    def scene(self, rule, gap, y0=0.01, procs=None):
        xm = 0.5 * (0.0095 + 0.0105 + 1e-5)  # the merged grain's centre
        rf = 0.5 * DP * 2 ** (1 / 3.0)         # and its regular radius
        s = base(lx=0.02, ly=0.02, lz=0.02, boundary="f f f", growth=self.THR, gravity=False, floor=False, rule=rule,
                 skin=self.SKIN, extra="growth_every 1000")
        if procs:
            s = s.replace("region        domain", "processors %s\nregion        domain" % procs, 1)
        s += single(1, 0.0095, y0, 0.01, DP, vy=self.V) + single(2, 0.0105 + 1e-5, y0, 0.01, DP, vy=self.V)
        s += single(3, xm, y0 + rf + 0.5 * DP + gap, 0.01, DP, vy=-self.V)
        # the merged grain is the only atom of more than 1.5 primary masses: its surface gap to
        # atom 3 from the two centres
        s += """run 1
variable big atom mass>{m}
variable rb atom r*v_big
variable xb atom x*v_big
variable yb atom y*v_big
compute mg all reduce max v_rb v_xb v_yb
variable ov equal c_mg[1]+{r3}-sqrt((x[3]-c_mg[2])^2+(y[3]-c_mg[3])^2)
region zone block 0.008 0.0113 {ylo} {yhi} INF INF units box
fix coa all mcg/coarsen region zone target $(2^(1/3)) every 10
fix track all ave/time 1 1 1 v_ov v_etot f_cg[6] f_cg[10] file track.txt
run 1500
""".format(m=1.5 * MP, r3=0.5 * DP, ylo=y0 - 0.0006, yhi=y0 + 0.0006)
        return s

    def check(self, rule, gap, **kw):
        wd, out = H.run(self.scene(rule, gap, **kw), nprocs=2 if kw.get("procs") else 1)
        tr = [r for r in H.read_table(os.path.join(wd, "track.txt")) if r[0] >= 10]  # from the bundling on
        # born shrunk at step 10, it reaches its size at its first look (that step)
        self.assertEqual(tr[0][3], 0)
        k = next(k for k, r in enumerate(tr) if r[1] > 0.0)  # first step in contact
        # the collision's peak overlap: a linear spring-dashpot at the softest stiffness a
        # contact of these factors has (kn at l = 1), plus the growth cap of the grower
        meff = 2.0 * MP * MP / (3.0 * MP)
        bound = H.delta_max(KN, meff, 0.9, 2 * self.V) + self.THR * DP * 2 ** (1 / 3.0)
        peak = max(r[1] for r in tr)
        self.assertLess(peak, bound, "the grain and its neighbour overlapped unseen")
        # they part with no more energy than they came with and growth put in
        e_in, e_out = tr[k - 1][2], tr[-1][2]
        self.assertLess(tr[-1][1], 0.0, "the collision did not end in the run")
        self.assertLessEqual(e_out, e_in + tr[-1][4] + 1e-9 * e_in)

    def test_no_contact_missed(self):
        for rule in ("relax", "free"):
            for gap in (0.01e-3, 0.04e-3, -0.08e-3, -0.1e-3):
                with self.subTest(rule=rule, gap=gap):
                    self.check(rule, gap)

    def test_two_ranks(self):
        # the cut between the ranks between the grain and its neighbour
        for gap in (0.03e-3, -0.1e-3):
            with self.subTest(gap=gap):
                self.check("relax", gap, y0=0.0094, procs="1 2 1")


if __name__ == "__main__":
    unittest.main()
