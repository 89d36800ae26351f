"""fix mcg/balance: the cut planes follow the entities, nothing is lost, mass and momentum
stay exact, and the physics is that of the unbalanced run."""
import unittest

import mcg_harness as H
from mcg_scenes import base, fill, floor_stl

LINE = "fix mcg/balance"


def balance_lines(out):
    """(step, before, after) of every rebalance the fix reported"""
    rows = []
    for line in out.splitlines():
        if line.startswith(LINE) and "imbalance" in line:
            w = line.split()
            i = w.index("imbalance")
            rows.append((int(w[i - 1].rstrip(":")), float(w[i + 1]), float(w[i + 3])))
    return rows


class Gas(unittest.TestCase):
    """A gas of grains released from one end of a periodic box, no gravity, on 2 ranks split
    along x: at first one rank holds every grain; the balancer follows them as they spread."""

    P = 'run 0 post no\nprint "MCG {tag} $(count(all)) $(mass(all)) $(v_px) $(v_py) $(v_pz) $(v_pabs) $(ke) $(f_bal[1]) $(f_bal[4])"\n'

    def script(self, thresh):
        s = base(lx=0.04, ly=0.012, lz=0.012, boundary="p p p", gravity=False, floor=False)
        s = s.replace("region        domain", "processors 2 1 1\nregion        domain", 1)
        s += fill(0.001, 0.3, 0.0, 0.012, lx=0.01, ly=0.012).replace(
            "overlapcheck yes", "overlapcheck yes vel uniform 0.0 0.0 0.0 0.4 0.4 0.4")
        s += "variable mvabs atom mass*sqrt(vx*vx+vy*vy+vz*vz)\ncompute pabs all reduce sum v_mvabs\n"
        s += "variable pabs equal c_pabs\nthermo_style custom step atoms ke c_pabs\n"
        s += "fix bal all mcg/balance every 500 thresh %g dims x\n" % thresh
        s += "variable imb equal f_bal[1]\nfix avimb all ave/time 500 1 500 v_imb ave running\n"
        s += "run 1\n" + self.P.format(tag="start") + "run 20000\n" + self.P.format(tag="end")
        s += 'print "MCG avimb $(f_avimb)"\n'
        return s

    def test_follows_the_grains_and_conserves(self):
        _, out = H.run(self.script(1.05), nprocs=2)
        a, b = H.marked(out, "start"), H.marked(out, "end")
        self.assertGreater(a[0], 500)
        bal = balance_lines(out)
        self.assertGreaterEqual(len(bal), 2, "the balancer never moved the cuts")
        self.assertGreater(bal[0][1], 1.8, "the start was not imbalanced (all grains on one rank)")
        self.assertLess(bal[0][2], 1.1, "the first rebalance did not even the ranks: %s" % (bal[0],))
        self.assertLess(b[7], 1.15, "imbalance at the last check %g" % b[7])
        self.assertEqual(a[0], b[0], "grains lost")
        self.assertAlmostEqual(a[1], b[1], delta=1e-14 * a[1])
        scale = a[5]  # sum of m |v|: momentum is conserved to round-off against it
        for k in (2, 3, 4):
            self.assertLess(abs(b[k] - a[k]), 1e-12 * scale, "momentum %d: %g -> %g" % (k - 2, a[k], b[k]))
        # the same gas, unbalanced (the fix only measures): the same cooling, within scatter
        _, out0 = H.run(self.script(1e9), nprocs=2)
        a0, b0 = H.marked(out0, "start"), H.marked(out0, "end")
        self.assertEqual(balance_lines(out0), [])
        self.assertEqual(a0[7], 2.0, "all grains start on one rank")
        imb, imb0 = H.marked(out, "avimb")[0], H.marked(out0, "avimb")[0]
        self.assertLess(imb, 1.1, "mean imbalance %g balanced" % imb)
        self.assertGreater(imb0, 1.3, "mean imbalance %g unbalanced" % imb0)
        self.assertAlmostEqual(a0[6], a[6], delta=1e-9 * a[6])  # the same start
        self.assertLess(abs(b[6] - b0[6]) / b0[6], 0.1, "kinetic energy %g balanced, %g not" % (b[6], b0[6]))


class Discharge(unittest.TestCase):
    """A factor-2 bed falling through a refinement zone into a deleting mesh outlet, on 2 ranks
    stacked in z (the bed ends on the lower one): with fix mcg/factor, mcg/refine, mesh/surface
    and massflow/mesh. Every grain is in the box or counted by the outlet, exactly, balanced or
    not; the balanced run keeps the ranks even and discharges as the unbalanced one."""

    P = 'run 0 post no\nprint "MCG {tag} $(count(all)) $(mass(all)) $(f_flow[1]) $(f_cg[2]) $(f_cg[7]) $(f_bal[1]) $(f_bal[4]) $(f_flow[5])"\n'

    def script(self, thresh):
        s = base(lz=0.03, boundary="p p f", floor=False).replace(
            "region        domain block 0 0.012 0 0.012 0 0.03",
            "processors 1 1 2\nregion        domain block 0 0.012 0 0.012 -0.01 0.03")
        s += fill(0.002, 0.25, 0.004, 0.029) + "run 1\n"
        s += ("region zone block INF INF INF INF INF 0.012 units box\n"
              "fix fine all mcg/refine region zone target 1 every 50\n"
              "fix omesh all mesh/surface file outlet.stl type 2\n"
              "fix flow all massflow/mesh mesh omesh vec_side 0 0 -1 count once delete_atoms yes\n"
              "fix bal all mcg/balance every 300 thresh %g dims z\n"
              "variable imb equal f_bal[1]\nfix avimb all ave/time 100 1 100 v_imb ave running\n" % thresh)
        s += self.P.format(tag="start") + "run 20000\n" + self.P.format(tag="end") + 'print "MCG avimb $(f_avimb)"\n'
        return s

    def test_outlet_zone_and_mesh_across_moving_cuts(self):
        runs = {}
        for thresh in (1.1, 1e9):
            _, out = H.run(self.script(thresh), files={"outlet.stl": floor_stl(0.012, 0.012)}, nprocs=2)
            a, b, imb = H.marked(out, "start"), H.marked(out, "end"), H.marked(out, "avimb")[0]
            with self.subTest(thresh=thresh):
                # mass in the box + mass deleted by the outlet = the start's, to round-off
                self.assertAlmostEqual(b[1] + b[7], a[1], delta=1e-12 * a[1])
                self.assertGreater(b[2], 0.1 * a[1], "too little left through the outlet")
                self.assertGreater(b[4], 100, "too few refinements")
            runs[thresh] = (b, imb, balance_lines(out))
            print("thresh %g: mean imbalance %.3f, rebalances %d, counted %.6g kg, refinements %d"
                  % (thresh, imb, b[6], b[2], b[4]))
        (bb, imb_b, lines_b), (b0, imb_0, lines_0) = runs[1.1], runs[1e9]
        self.assertGreater(len(lines_b), 1)
        self.assertEqual(lines_0, [])
        self.assertGreater(imb_0, 1.2, "the unbalanced run was not uneven (mean imbalance %g)" % imb_0)
        self.assertLess(imb_b, 1.12, "mean imbalance %g with balancing (%g without)" % (imb_b, imb_0))
        # the same discharge within scatter: counted mass and refinements within 8 %
        self.assertLess(abs(bb[2] - b0[2]) / b0[2], 0.08, "counted mass %g balanced, %g not" % (bb[2], b0[2]))
        self.assertLess(abs(bb[4] - b0[4]) / b0[4], 0.08, "refinements %g balanced, %g not" % (bb[4], b0[4]))


class BadInput(unittest.TestCase):
    def fails(self, tail, needle, pre=""):
        s = base() + fill(0.002, 0.2, 0.004, 0.02) + pre + tail + "run 10\n"
        _, out = H.run(s, expect_fail=True)
        self.assertIn(needle, out)

    def test_bad_values(self):
        self.fails("fix bal all mcg/balance every 0\n", "'every' must be >= 1, got '0'")
        self.fails("fix bal all mcg/balance thresh 0.9\n", "must be >= 1, got '0.9'")
        self.fails("fix bal all mcg/balance dims w\n", "'dims' takes the axes as letters x, y, z")
        self.fails("fix bal all mcg/balance weight atoms\n", "'weight' must be 'entities' or 'neighbors', got 'atoms'")
        self.fails("fix bal all mcg/balance every\n", "keyword 'every' needs a value")
        self.fails("fix bal all mcg/balance speed 2\n", "unknown keyword 'speed'")
        # not numbers: named with the keyword, not LIGGGHTS' generic "Expected ... parameter"
        self.fails("fix bal all mcg/balance every 10x\n", "keyword 'every' needs a number of steps, got '10x'")
        self.fails("fix bal all mcg/balance thresh abc\n", "keyword 'thresh' needs a max / mean ratio, got 'abc'")

    def test_must_come_after_fixes_that_change_atoms(self):
        self.fails("fix bal all mcg/balance\nregion z block INF INF INF INF INF 0.01 units box\n"
                   "fix fine all mcg/refine region z target 1 every 50\n",
                   "must be defined after fix fine (style mcg/refine)")


if __name__ == "__main__":
    unittest.main()
