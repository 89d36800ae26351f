"""Level transitions that do not stir: a grain refined or bundled in empty space keeps zero
kinetic energy (its children never touch each other), and growth keeps the angular momentum
I omega of every growing entity, so the paper's spin rules hold at the regular size."""
import math
import os
import unittest

import mcg_harness as H
from mcg_scenes import DP, KN, MP, REFINE_ALL, TRACK, base, single, state, STATE


def empty_space(rule, threshold, law="l2", skin=0.0003, growth_steps=1):
    return base(lx=0.02, ly=0.02, lz=0.02, boundary="f f f", law=law, growth=threshold, gravity=False,
                floor=False, rule=rule, skin=skin, growth_steps=growth_steps)


# two paces of growth: a grower in free space reaches its size at its first look (the lists
# are built at the regular radii, nothing limits it), and slowed to r_reg / 200 a step, a
# twentieth of its size a look, so that the growth can be watched
PACES = (dict(growth_steps=200), dict(growth_steps=1))


class IsolatedRefinement(unittest.TestCase):
    """One grain at rest, no gravity, refined in empty space: its children must stay at rest
    through their whole growth, for every ladder step and threshold."""

    def check(self, rule, threshold, l_parent, k_children, orient="axes"):
        for kw in PACES:
            with self.subTest(**kw):
                self.check_pace(rule, threshold, l_parent, k_children, orient, kw)

    def check_pace(self, rule, threshold, l_parent, k_children, orient, kw):
        s = empty_space(rule, threshold, **kw) + single(1, 0.01, 0.01, 0.01, l_parent * DP)
        s += "run 1\n" + STATE.format(tag="before") + TRACK + """
region zone block INF INF INF INF INF INF units box
fix ref all mcg/refine region zone target 1 every 10 orient %s
run 3000
variable skew atom abs(abs(x-0.01)-abs(y-0.01))
compute skew all reduce max v_skew
fix skew all ave/time 1 1 1 c_skew file skew.txt
""" % orient + STATE.format(tag="after")
        wd, out = H.run(s)
        skew = H.read_table(os.path.join(wd, "skew.txt"))[-1][1]
        if orient == "axes" and k_children == 8:  # the cube along the box axes
            self.assertLess(skew, 1e-12)
        if orient == "random":  # turned: the cube's corners off the diagonals
            self.assertGreater(skew, 0.01 * DP)
        b, a = state(out, "before"), state(out, "after")
        self.assertEqual(a["n"], k_children)
        self.assertEqual(a["nref"], 1)
        self.assertEqual(a["shrunk"], 0, "children did not reach their regular size")
        self.assertEqual(a["rep"], b["rep"])
        self.assertLessEqual(abs(a["mass"] - b["mass"]), 1e-15 * b["mass"])
        tr = H.read_table(os.path.join(wd, "track.txt"))
        # zero kinetic energy (translation and rotation) at every step, zero momentum
        self.assertEqual(max(r[1] for r in tr), 0.0)
        self.assertEqual(max(r[2] for r in tr), 0.0)
        for p in a["p"]:
            self.assertEqual(p, 0.0)

    def test_eight_children(self):
        for rule in ("relax", "threshold"):
            for thr in (0.015, 0.001):
                with self.subTest(rule=rule, threshold=thr):
                    self.check(rule, thr, 2.0, 8)

    def test_turned_pattern(self):
        # orient random: each parent's pattern turned by its own rotation, still sibling-free
        for rule in ("relax", "threshold"):
            for l, k in ((2.0, 8), (4.0 ** (1.0 / 3.0), 4)):
                with self.subTest(rule=rule, children=k):
                    self.check(rule, 0.015, l, k, orient="random")

    def test_intermediate_steps(self):
        # n = 2 and n = 4 grains split into 2 and 4 primary particles
        for rule in ("relax", "threshold"):
            for l, k in ((2.0 ** (1.0 / 3.0), 2), (4.0 ** (1.0 / 3.0), 4)):
                with self.subTest(rule=rule, children=k):
                    self.check(rule, 0.015, l, k)


AUDIT = 'print "MCG audit $(f_cg[11]) $(f_cg[12]) $(f_cg[13]) $(f_cg[14]) $(f_cg[15]) $(f_cg[16]) $(f_cg[17])"\n'


def audit_line(out, what):
    """the run-end audit line of fix mcg/factor for 'refinements' or 'coarsenings' (last one)"""
    lines = [l for l in out.splitlines() if ("%s so far changed mass by" % what) in l]
    if not lines:
        raise KeyError("no audit line for %s" % what)
    w = lines[-1].replace(",", " ").split()
    return dict(mass=float(w[w.index("mass") + 2]), momentum=float(w[w.index("momentum") + 2]))


class SpinThroughGrowth(unittest.TestCase):
    """The spin rules of the paper at the regular size, I omega constant while growing."""

    def test_refined_spinning_grain(self):
        # growth watched: over 20 looks, and over 2
        for kw in (dict(growth_steps=200), dict(growth_steps=20)):
            with self.subTest(**kw):
                self.refined_spinning_grain(kw)

    def spinning_grain_refined(self, spin="", **kw):
        """a grain of factor 2 spinning at 100 rad/s about z, refined at rest in empty space
        (fix mcg/refine's spin keyword if given): the run, its final state (8 children asserted),
        the audit line and the parent's angular momentum and rotational energy"""
        s = empty_space("relax", 0.015, **kw) + single(1, 0.01, 0.01, 0.01, 2 * DP) + "set atom 1 omegaz 100\n"
        s += (REFINE_ALL.replace("target 1 every 10", "target 1 every 10 spin " + spin) if spin else REFINE_ALL) + AUDIT
        wd, out = H.run(s)
        a = state(out, "after")
        self.assertEqual(a["n"], 8)
        return wd, out, a, H.marked(out, "audit"), 0.4 * 8 * MP * DP ** 2 * 100.0, 0.5 * 0.4 * 8 * MP * DP ** 2 * 100.0 ** 2

    def refined_spinning_grain(self, kw):
        wd, out, a, audit, lz_p, ke_p = self.spinning_grain_refined(**kw)
        # the audit of the refinement (break caught: a wrong sign, a missing child, spin or
        # orbital terms mixed up): against closed forms. The paper's rule at the regular size
        # halves the spin angular momentum (8 children of l = 1 at 2 omega) and keeps the
        # rotational energy; born at (2 - sqrt 3) of their regular radius with I omega
        # kept, the children hold (r_reg / r_start)^2 = 1 / (2 - sqrt 3)^2 times the parent's
        # rotational energy at birth, which their growth removes
        ke_t, ke_r, dl, c_t, c_r, c_l, g_r = audit
        self.assertEqual(ke_t, 0.0)
        self.assertAlmostEqual(dl / lz_p, 0.5, delta=1e-9)
        # start radius / parent radius: 1 - sqrt(3) g / 2, children at +-g d/2 (g = 1 + 1e-9, the
        # pattern's sibling clearance, physics/refine_pattern.h)
        rs = 1.0 - math.sqrt(3.0) * 0.5 * (1.0 + 1e-9)
        self.assertAlmostEqual(ke_r / ke_p, (0.5 / rs) ** 2 - 1.0, delta=1e-9)
        self.assertEqual((c_t, c_r, c_l), (0.0, 0.0, 0.0))
        # growth to the regular size took back exactly the rotational energy the birth added
        self.assertAlmostEqual(g_r / ke_r, -1.0, delta=1e-9)
        al = audit_line(out, "refinements")
        self.assertLess(abs(al["mass"]), 1e-15 * 8 * MP)
        self.assertEqual(al["momentum"], 0.0)
        self.assertEqual(a["shrunk"], 0)
        tr = H.read_table(os.path.join(wd, "track.txt"))
        born = [r for r in tr if r[0] >= 10]
        # no translation
        self.assertEqual(max(r[1] for r in born), 0.0)
        # children at 200 rad/s once grown (omega l_parent / l_child)
        # (fix ave/time writes 6 significant digits)
        self.assertAlmostEqual(tr[-1][4], 200.0, delta=2e-6 * 200)
        self.assertAlmostEqual(tr[-1][5], 200.0, delta=2e-6 * 200)
        # they were born shrunk, so faster, and I omega did not change while they grew
        self.assertLess(born[0][6], 0.5 * DP * 0.999, "children were not born shrunk")
        self.assertGreater(born[0][4], 200.0 * 1.01)
        lz = [r[3] for r in born]
        self.assertLess((max(lz) - min(lz)) / max(lz), 2e-6)
        # the paper's rule at the regular size: 8 children of l = 1 at 2 omega hold half the
        # parent's spin angular momentum
        lz_parent = 0.4 * 8 * MP * DP ** 2 * 100.0
        self.assertAlmostEqual(lz[-1] / lz_parent, 0.5, delta=5e-6)

    def test_refined_spinning_grain_rigid(self):
        # spin rigid: the children move as the parent's rigid body at w' = 0.4 w / J, J / (M R^2)
        # = (2/3) |d|^2 + 0.4 rs^2 (the cube's isotropic inertia about the centre): the audit
        # shows no change of angular momentum, and the kinetic energy (now partly translation,
        # the children's orbital motion) falls to 0.4 / J of the parent's. Break caught: the
        # children given w' but not the velocity w' x d (angular momentum 0.5 of the parent's
        # lost, no translation)
        wd, out, a, audit, lz_p, ke_p = self.spinning_grain_refined(spin="rigid")
        ke_t, ke_r, dl, c_t, c_r, c_l, g_r = audit
        g = 1.0 + 1e-9
        d2 = 3.0 * (0.5 * g) ** 2
        rs = 1.0 - math.sqrt(d2)
        J = 2.0 / 3.0 * d2 + 0.4 * rs * rs
        self.assertLess(dl / lz_p, 1e-12)
        self.assertAlmostEqual((ke_t + ke_r) / ke_p, 0.4 / J - 1.0, delta=1e-9)
        # the orbital share: (2/3) |d|^2 / J of what the children hold
        self.assertAlmostEqual(ke_t / ke_p, 0.4 / J * (2.0 / 3.0 * d2) / J, delta=1e-9)
        self.assertEqual((c_t, c_r, c_l), (0.0, 0.0, 0.0))
        al = audit_line(out, "refinements")
        self.assertLess(abs(al["momentum"]), 1e-18)
        self.assertEqual(a["shrunk"], 0)
        for p in a["p"]:
            self.assertLess(abs(p), 1e-18)

    def test_merged_spinning_pair(self):
        # growth watched, and so within a small skin (a build every few steps)
        for kw in (dict(growth_steps=200), dict(growth_steps=200, skin=0.0001)):
            with self.subTest(**kw):
                self.merged_spinning_pair(kw)

    def merged_spinning_pair(self, kw):
        s = empty_space("relax", 0.015, law="l2", **kw)
        s += single(1, 0.0095, 0.01, 0.01, DP) + single(2, 0.0105 + 1e-5, 0.01, 0.01, DP)
        s += "set atom 1 omegaz 100\nset atom 2 omegaz 100\n"
        s += "run 1\n" + TRACK + """
region zone block INF INF INF INF INF INF units box
fix coa all mcg/coarsen region zone target $(2^(1/3)) every 10
run 3000
""" + STATE.format(tag="after") + AUDIT
        wd, out = H.run(s)
        # the audit of the merge, against closed forms: at rest, no translation; the paper's
        # rule w = (w1 + w2) / (2 cbrt 2) at the regular radius cbrt(2) r gives the grain
        # cbrt(2) times the pair's spin angular momentum (it creates angular momentum) and the
        # pair's rotational energy; born at r with I omega kept, cbrt(4) times that energy
        ke_t, ke_r, dl, c_t, c_r, c_l, g_r = H.marked(out, "audit")
        self.assertAlmostEqual(g_r / c_r, -1.0, delta=1e-9)  # growth takes the birth's excess back
        l_pair = 2 * 0.4 * MP * (0.5 * DP) ** 2 * 100.0
        ke_pair = 2 * 0.5 * 0.4 * MP * (0.5 * DP) ** 2 * 100.0 ** 2
        self.assertEqual((ke_t, ke_r, dl), (0.0, 0.0, 0.0))
        self.assertEqual(c_t, 0.0)
        self.assertAlmostEqual(c_l / l_pair, 2 ** (1 / 3.0) - 1.0, delta=1e-9)
        self.assertAlmostEqual(c_r / ke_pair, 4 ** (1 / 3.0) - 1.0, delta=1e-9)
        a = state(out, "after")
        self.assertEqual(a["n"], 1)
        self.assertEqual(a["ncoa"], 1)
        self.assertEqual(a["shrunk"], 0)
        tr = H.read_table(os.path.join(wd, "track.txt"))
        born = [r for r in tr if r[0] >= 10]
        # at the regular size (omega1 + omega2) / (2 cbrt 2)
        self.assertAlmostEqual(tr[-1][4], 200.0 / (2 * 2 ** (1 / 3.0)), delta=2e-6 * 80)
        self.assertGreater(born[0][4], 1.2 * tr[-1][4], "the merged grain was not born shrunk and faster")
        lz = [r[3] for r in born]
        self.assertLess((max(lz) - min(lz)) / max(lz), 2e-6)
        self.assertEqual(max(r[1] for r in born), 0.0)
