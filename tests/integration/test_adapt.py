"""Geometry-adaptive MCG (fix mcg/adapt): every entity ends at the ladder level its resolution
number calls for, mass and the represented count stay exact, an entity that has changed level
does not change back (hysteresis), a user's refinement zone keeps priority, and bad input is
refused with the fix's name and the bad value."""
import unittest

from mcgtools import stl
import mcg_harness as H
from mcg_scenes import LEVELS, STATE, base, levels_of, single, state

# the constriction: the square [0.004, 0.008]^2 at z = 0.005 (width 4 mm); the ladder 4 2 1,
# refine where N = (s + w) / (l d_p) < 15, coarsen where N > 40 (d_p = 1 mm)
W, ZC = 0.004, 0.005
SQUARE = stl.stl_text(stl.rect(0.004, 0.008, 0.004, 0.008, ZC), "constriction")
ADAPT = "fix cm all mesh/surface file square.stl type 2\nfix ad all mcg/adapt every 10 constriction cm ladder 4 2 1"


def cube_of_eight(first, x, y, z, d):
    """eight touching grains of diameter d round (x, y, z): a refined grain's children"""
    s, i = "", first
    for dx in (-0.5, 0.5):
        for dy in (-0.5, 0.5):
            for dz in (-0.5, 0.5):
                s += single(i, x + dx * d, y + dy * d, z + dz * d, d)
                i += 1
    return s


def scene(tail, extra="", steps=20000):
    """isolated grains above the constriction's centre, at rest, no gravity: nothing touches
    across groups, so every level follows from the distances alone. Factor 4 at s = 10, 40
    and 70 mm; eight touching factor-1 grains at s = 100 mm."""
    s = base(lx=0.012, ly=0.012, lz=0.13, boundary="f f f", gravity=False, floor=False)
    s += single(1, 0.006, 0.006, ZC + 0.010, 0.004) + single(2, 0.006, 0.006, ZC + 0.040, 0.004)
    s += single(3, 0.006, 0.006, ZC + 0.070, 0.004) + cube_of_eight(4, 0.006, 0.006, ZC + 0.100, 0.001)
    s += STATE.format(tag="before") + tail + extra
    s += "run %d\n" % steps + LEVELS.format(tag="lev") + STATE.format(tag="after")
    s += 'print "MCG ops $(f_ad[1]) $(f_ad[2]) $(f_ad[3]) $(f_cg[10])"\n'
    return s


class Adapt(unittest.TestCase):
    def test_levels_follow_the_resolution_number(self):
        s = scene(ADAPT + "\n", extra="run 20000\n" + 'print "MCG ops1 $(f_ad[1]) $(f_ad[2])"\n')
        wd, out = H.run(s, files={"square.stl": SQUARE})
        lev = levels_of(out, "lev")
        b, a = state(out, "before"), state(out, "after")
        # s = 10 mm: factor 4 refines (N = 3.5), its children (N = 7) too: 64 of factor 1
        # (N = 14, kept); s = 40 mm: N = 11 refines to 2 (N = 22, kept): 8 of factor 2;
        # s = 70 mm: N = 18.5, kept; s = 100 mm: N = 104 coarsens the eight of factor 1
        # through the cbrt(2) intermediates into one of factor 2 (N = 52 asks for 4: no
        # partner, it stays)
        self.assertEqual(lev, {1.0: 64, 2.0: 9, 4.0: 1})
        self.assertEqual(a["n"], 74)
        self.assertEqual(a["rep"], b["rep"])
        self.assertEqual(b["rep"], 3 * 64 + 8)
        self.assertLessEqual(abs(a["mass"] - b["mass"]) / b["mass"], 1e-12)
        self.assertEqual(a["shrunk"], 0)
        # refinements: 1 + 8 + 1; coarsenings: 4 + 2 + 1; the width read from the mesh
        ops = H.marked(out, "ops")
        self.assertEqual(ops[:2], [10, 7])
        self.assertAlmostEqual(ops[2], W, delta=1e-12)
        # hysteresis: 20,000 more steps change nothing
        self.assertEqual(H.marked(out, "ops1"), ops[:2])
        # the refined grains are not pushed (the sibling-free pattern, growth into free space);
        # what moves is the cube, whose merged grains grow against their touching neighbours:
        # its kinetic energy stays within the growth work fix mcg/factor reports
        self.assertLessEqual(a["e"], ops[3] * (1 + 1e-9))
        print("kinetic energy %g J, growth work %g J" % (a["e"], ops[3]))

    def test_two_ranks(self):
        # the box is cut in z: the constriction's triangles live on the lower rank only and are
        # gathered; the same levels and operations as on one rank
        wd, out = H.run(scene(ADAPT + "\n"), nprocs=2, files={"square.stl": SQUARE})
        self.assertEqual(levels_of(out, "lev"), {1.0: 64, 2.0: 9, 4.0: 1})
        self.assertEqual(H.marked(out, "ops")[:2], [10, 7])
        self.assertIn("(2 triangles)", out)

    def test_refinement_zone_keeps_priority(self):
        # a zone that refines everything above s = 90 mm to factor 1: the cube is not coarsened
        zone = "region fine block INF INF INF INF %g INF units box\nfix z all mcg/refine region fine target 1 every 10\n" % (
            ZC + 0.09)
        wd, out = H.run(scene(ADAPT + "\n" + zone), files={"square.stl": SQUARE})
        lev = levels_of(out, "lev")
        self.assertEqual(lev, {1.0: 72, 2.0: 8, 4.0: 1})
        self.assertEqual(H.marked(out, "ops")[1], 0)

    def test_refine_only(self):
        # coarsen no: the cube of eight keeps its factor; the refinements are those above
        wd, out = H.run(scene(ADAPT + " coarsen no\n"), files={"square.stl": SQUARE})
        self.assertEqual(levels_of(out, "lev"), {1.0: 72, 2.0: 8, 4.0: 1})
        self.assertEqual(H.marked(out, "ops")[:2], [10, 0])
        self.assertIn("never coarsen", out)

    def test_region_restricts(self):
        # adapt only below s = 20 mm: the grain at 40 mm and the cube keep their factors
        reg = "region low block INF INF INF INF INF %g units box\n" % (ZC + 0.02)
        wd, out = H.run(scene(reg + ADAPT + " region low\n"), files={"square.stl": SQUARE})
        self.assertEqual(levels_of(out, "lev"), {1.0: 72, 4.0: 2})


class AdaptBadInput(unittest.TestCase):
    def fails(self, line, *needles):
        s = base(lz=0.02, growth=0.015) + single(1, 0.006, 0.006, 0.005, 0.002) + \
            "fix cm all mesh/surface file square.stl type 2\nregion r block INF INF INF INF INF INF units box\n" + \
            line + "\nrun 10\n"
        _, out = H.run(s, files={"square.stl": SQUARE}, expect_fail=True)
        for n in needles:
            self.assertIn(n, out)

    def test_bad_input(self):
        a = "fix ad all mcg/adapt every 10 "
        self.fails(a + "ladder 4 2 1", "mcg/adapt", "'constriction' is required")
        self.fails(a + "constriction cm", "mcg/adapt", "needs 'ladder l1 l2 ...' or both 'lmax' and 'lmin'")
        self.fails(a + "constriction cm ladder 4 3", "mcg/adapt", "ladder factors 4 and 3")
        self.fails(a + "constriction cm ladder 2", "mcg/adapt", "at least two factors")
        self.fails(a + "constriction cm lmax 4 lmin 3", "mcg/adapt", "lmax / lmin = 4 / 3 is not a power of two")
        self.fails(a + "constriction cm ladder 4 2 1 lmax 4 lmin 1", "either 'ladder' or 'lmax' and 'lmin'")
        self.fails(a + "constriction cm ladder 4 2 1 refine_below 15 coarsen_above 25", "mcg/adapt",
                   "coarsen_above 25 must exceed refine_below 15 times the ladder's largest step 2 (30)")
        self.fails(a + "constriction cm ladder 4 2 1 refine_below -1", "'refine_below' must be > 0, got '-1'")
        self.fails(a + "constriction cm ladder 4 2 1 width 0", "'width' must be > 0, got '0'")
        self.fails(a + "constriction cm ladder 4 2 1 sideways 3", "mcg/adapt", "unknown keyword 'sideways'")
        self.fails(a + "constriction r ladder 4 2 1", "mcg/adapt", "constriction 'r' is not a fix mesh/surface")
        self.fails(a + "constriction cm ladder 4 2 1 target 2", "mcg/adapt", "unknown keyword 'target'")
        self.fails("fix ad all mcg/adapt constriction cm ladder 4 2 1", "mcg/adapt", "keyword 'every' is required")
        self.fails(a + "constriction cm ladder 4 2 0.5", "'ladder': a factor must be >= 1, got '0.5'")
        self.fails(a + "constriction cm ladder 4 2 1 coarsen maybe", "mcg/adapt", "'coarsen' expects 'yes' or 'no', got 'maybe'")
        self.fails(a + "constriction cm ladder 4 2 1 coarsen no coarsen_above 50", "mcg/adapt",
                   "'coarsen_above' has no effect with 'coarsen no'")


if __name__ == "__main__":
    unittest.main()
