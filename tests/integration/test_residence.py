"""fix mcg/residence: records per primary particle through refinement and bundling."""
import unittest

import mcg_harness as H
from mcg_scenes import base, single


class Residence(unittest.TestCase):
    def test_records_per_primary_through_refine_and_merge(self):
        # fix mcg/residence: a primary in the zone for 50 steps of the window gets 50 dt; after
        # the window nothing is added. A factor-2 grain (8 primaries) refines into 8 children
        # that copy its record (0), the timed primary merges with an untimed one: the merged
        # grain's record (mean 25 dt, mean square (50 dt)^2 / 2) is the exact two-point
        # distribution {0, 50 dt}, and the total time of all primaries stays 50 dt
        dt = 3e-6
        s = base(lx=0.03, ly=0.03, lz=0.03, boundary="p p p", gravity=False, floor=False, dt=dt)
        s += single(1, 0.010, 0.010, 0.010, 0.002) + single(2, 0.020, 0.020, 0.020, 0.001) + \
            single(3, 0.0210, 0.020, 0.020, 0.001)
        s += """
region zone block 0.0195 0.0205 0.0195 0.0205 0.0195 0.0205 units box
fix res all mcg/residence region zone start 0 end %.12g
run 80
compute r1 all reduce sum f_mcgRes_res[1]
compute r2 all reduce max f_mcgRes_res[2]
thermo_style custom step atoms c_r1 c_r2 f_res[1]
run 0 post no
print "MCG before $(c_r1) $(c_r2) $(f_res[1]) $(f_res[2]) $(f_res[3]) $(f_res[4])"
region left block 0 0.015 INF INF INF INF units box
region right block 0.015 0.03 INF INF INF INF units box
fix fine all mcg/refine region left target 1 every 10
fix coarse all mcg/coarsen region right target 2 every 10
run 15
compute rmax all reduce max f_mcgRes_res[1]
compute m2max all reduce max f_mcgRes_res[2]
compute rmin all reduce min f_mcgRes_res[1]
thermo_style custom step atoms c_rmax c_m2max c_rmin f_res[1]
run 0 post no
print "MCG after $(count(all)) $(c_rmax) $(c_m2max) $(c_rmin) $(f_res[1]) $(f_res[3]) $(f_res[4])"
""" % (50 * dt)
        wd, out = H.run(s)
        r1, r2, mean, inzone, prim, frac = H.marked(out, "before")
        T = 50 * dt
        self.assertAlmostEqual(r1 / T, 1.0, places=9)          # one primary, 50 steps
        self.assertAlmostEqual(r2 / T ** 2, 1.0, places=9)
        self.assertAlmostEqual(prim, 10.0, places=9)           # 8 + 1 + 1 primaries
        self.assertAlmostEqual(mean * prim / T, 1.0, places=9)  # mean per primary
        self.assertAlmostEqual(frac, 0.1, places=9)
        self.assertEqual(inzone, 1.0)
        n, rmax, m2max, rmin, mean, prim, frac = H.marked(out, "after")
        self.assertEqual(n, 9)                                 # 8 children + 1 merged grain
        self.assertAlmostEqual(rmax / (0.5 * T), 1.0, places=9)   # merged: mean of 50 dt and 0
        self.assertAlmostEqual(m2max / (0.5 * T * T), 1.0, places=9)
        self.assertEqual(rmin, 0.0)                            # children copy the parent's 0
        self.assertAlmostEqual(prim, 10.0, places=6)
        self.assertAlmostEqual(mean * prim / T, 1.0, places=6)  # total time conserved
        self.assertAlmostEqual(frac, 0.2, places=6)            # the merged grain: 2 of 10

    def test_bad_window_is_refused(self):
        s = base(gravity=False, floor=False) + "region zone block 0 0.01 0 0.01 0 0.01 units box\n"
        for args, msg in (("region zone start 0.5 end 0.1", "0 <= start < end"),
                          ("region nozone start 0 end 1", "unknown region 'nozone'"),
                          ("start 0 end 1", "keyword 'region' is required"),
                          ("region zone start 0", "'start' and 'end'")):
            wd, out = H.run(s + "fix res all mcg/residence %s\nrun 1\n" % args, expect_fail=True)
            self.assertIn(msg, out, args)


if __name__ == "__main__":
    unittest.main(verbosity=2)
