"""fix mcg/refine: dense beds refined at once, walls (mesh, primitive, pressed, moving), a
factor ratio of 16, fast grains and the time-step check, entities that leave a zone unrefined
(stability tests with asserted bounds)."""
import math
import os
import unittest

from mcgtools import stl

import mcg_harness as H
from mcg_scenes import (
    MP, base, fill, floor_stl, STATE, state, series, work_bound, BUDGET, assert_energy_budget,
    single, levels_of, LEVELS, DP, KN)


class RefineDenseBed(unittest.TestCase):
    """Hard case 1: refine every grain of a dense settled bed at once."""

    def run_case(self, threshold, mesh=False, rule=None, steps=40000, rate=None):
        s = base(lz=0.04, growth=threshold, mu=0.05, lid=True, mesh_floor=mesh, rule=rule, rate=rate) + \
            fill(0.002, 0.3, 0.001, 0.039, seed_k=0)
        s += """
run 70000
region core block 0 0.012 0 0.012 0.004 0.012 units box
variable phi equal count(all,core)*{vg}/(0.012*0.012*0.008)
print "MCG phi $(v_phi)"
""".format(vg=math.pi / 6 * 0.002 ** 3) + STATE.format(tag="before") + 'print "MCG e0 $(v_etot) $(v_pe)"\n' + """
unfix m4
fix  m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
region everything block INF INF INF INF INF INF units box
fix ref all mcg/refine region everything target 1 every 100
fix track all ave/time 10 1 10 v_etot c_dmax f_cg[6] f_cg[9] {budget} file track.txt
run {steps}
""".format(steps=steps, budget=BUDGET) + STATE.format(tag="after") + 'print "MCG work $(f_cg[10]) $(f_cg[9])"\n'
        wd, out = H.run(s, files={"floor.stl": floor_stl(0.012, 0.012)} if mesh else None)
        b, a = state(out, "before"), state(out, "after")
        a["work"], a["ratio"] = H.marked(out, "work")
        phi = H.marked(out, "phi")[0]
        b["e0"], b["pe0"] = H.marked(out, "e0")
        tr = series(os.path.join(wd, "track.txt"))
        return b, a, phi, tr

    def check(self, threshold, mesh=False, rule=None, waiting=0.0, rate=None):
        """steps after the refinement: at the cap 0.1 % the children have grown after about
        20,000 (0.06 s) and the bed is at rest (kinetic energy below 1e-3 of its peak) by
        25,000: 40,000; at 1.5 % growth stirs the bed for longer (the relax rule's kinetic
        energy is still 0.04 of its peak after 40,000): 80,000"""
        steps = 40000 if threshold < 0.005 else 80000
        b, a, phi, tr = self.run_case(threshold, mesh, rule, steps, rate)
        self.assertGreaterEqual(phi, 0.58, "bed not dense enough for the hard case")
        # every grain refined into 8, nothing lost, mass and represented count exact
        self.assertEqual(a["n"], 8 * b["n"])
        self.assertEqual(a["nref"], b["n"])
        self.assertEqual(a["rep"], b["rep"])
        self.assertLessEqual(abs(a["mass"] - b["mass"]) / b["mass"], 1e-12)
        # all children grew back to their regular size; with waiting > 0, at most that
        # fraction waits, and only because its neighbours press it beyond the threshold
        # (relax rule: no pushing beyond the cap)
        self.assertLessEqual(a["shrunk"], waiting * a["n"])
        if a["shrunk"] > 0:  # f_cg[9] at the last step of the run (the track)
            self.assertGreater(tr[-1][4], threshold, "a grower waits without being pressed")
        e = [r[1] for r in tr]
        dmax = [r[2] for r in tr]
        w = work_bound(a["n"], DP, threshold)
        # the kinetic energy within what growth, the refinements and gravity fed in (measured
        # peaks: 1.1e-5 to 9.5e-4 J, 0.2 to 0.4 of their budgets at that time)
        assert_energy_budget(self, tr, 1, b["e0"], b["pe0"])
        # the largest overlap, of the child diameter: the relax rule never pushes past its cap,
        # so the cap plus the bed's weight (below 1 %; measured 0.52 % at the cap 0.1 %, 0.79 %
        # at 1.5 %); the paper's threshold rule jumps to the cap at every look and overshoots
        # (measured 4.3 caps at 1.5 %, 9.5 at 0.1 %): 5 caps + 1 %
        relax = rule != "threshold"
        cap = threshold + 0.01 if relax else 5 * threshold + 0.01
        self.assertLess(max(dmax) / DP, cap, "largest overlap %g of the child diameter" % (max(dmax) / DP))
        self.assertLess(e[-1], 1e-2 * max(e), "bed did not settle again")
        # the growth work reported is positive and within the rule's bound
        self.assertGreater(a["work"], 0.0)
        self.assertLess(a["work"], w)
        return b, a, max(e), w, max(dmax)

    def test_threshold_hopper(self):
        # the paper's rule and the relax rule at the hoppers' threshold: relax does less work
        # on the bed and stirs it less
        _, a_thr, e_thr, _, _ = self.check(0.015, rule="threshold")
        _, a_rel, e_rel, _, _ = self.check(0.015, rule="relax")
        self.assertLess(a_rel["work"], a_thr["work"])
        self.assertLess(e_rel, e_thr)

    def test_threshold_wurster(self):
        self.check(0.001, rule="threshold")
        # relax at 0.1 %: the settled, lidded bed presses some children beyond the cap; they
        # wait (at most 1 % of them; 14 of 2784 here, at rest from step 20,000 on, each
        # pressed to 1.4 x the cap) instead of being forced. Growth rate 0.1 % of the
        # diameter per collision time: the bed grows back within the 40,000 steps (the default
        # 0.03 % needs about 3 x as many) and is pushed harder, the more demanding case for the
        # energy and overlap bounds
        self.check(0.001, rule="relax", waiting=1e-2, rate=0.001)

    def test_mesh_floor(self):
        self.check(0.015, mesh=True)


class Walls(unittest.TestCase):
    def test_refine_touching_walls(self):
        # hard case 2: grains resting on a mesh floor and against a primitive side wall are
        # refined: no child centre beyond a wall, the overlaps stay bounded
        files = {"floor.stl": floor_stl(0.012, 0.012)}
        s = base(boundary="f p f", mesh_floor=True, lz=0.02) + \
            "fix side all wall/gran model hooke/cg tangential history/cg primitive type 2 xplane 0.0 scaling l2\n" + \
            "fix side2 all wall/gran model hooke/cg tangential history/cg primitive type 2 xplane 0.012 scaling l2\n" + \
            fill(0.002, 0.3, 0.001, 0.019)
        s += """
run 40000
region all2 block INF INF INF INF INF INF units box
fix fine all mcg/refine region all2 target 1 every 100
variable xmin equal bound(all,xmin)
variable zmin equal bound(all,zmin)
compute rad all property/atom radius
variable wo1 atom c_rad-x
variable wo2 atom x+c_rad-0.012
compute wmax all reduce max v_wo1 v_wo2
fix wb all ave/time 10 1 10 v_xmin v_zmin c_dmax c_wmax[1] c_wmax[2] v_etot {budget} file wb.txt
run 10000
""".format(budget=BUDGET) + STATE.format(tag="after")
        s = s.replace("run 40000\n", "run 40000\nrun 0 post no\nprint \"MCG e0 $(v_etot) $(v_pe)\"\n", 1)
        wd, out = H.run(s, files=files)
        e0, pe0 = H.marked(out, "e0")
        a = state(out, "after")
        wb = series(os.path.join(wd, "wb.txt"))
        self.assertGreater(a["nref"], 100)
        self.assertGreater(min(r[1] for r in wb), 0.0)
        self.assertGreater(min(r[2] for r in wb), 0.0)
        # relax rule at the cap 1.5 %: the cap plus the bed's weight, between grains and at the
        # walls (growers beside the side walls respect them as they do their neighbours: a look
        # resolves only the walls a grower can reach before its near lists are taken again)
        self.assertLess(max(r[3] for r in wb) / DP, 0.015 + 0.01)
        wo = max(max(r[4], r[5]) for r in wb)
        self.assertLess(wo / DP, 0.015 + 0.01, "largest side-wall overlap %g" % wo)
        assert_energy_budget(self, wb, 6, e0, pe0)


    def test_zone_cutting_a_pressed_mesh_wall(self):
        # hard case: a zone boundary cuts an inclined mesh wall (a 37 degree slope, z = 0.012 (1 -
        # x / 0.016)) with a bed of factor-2 grains pressed onto it by its own weight (16 mm
        # deep); the zone (x < 8 mm) refines the grains on its half of the slope, those against
        # the mesh among them. Asserted: no child centre beyond the slope, the slope's overlaps
        # those of the cap and the bed's weight, the kinetic energy within its budget, the mass
        # kept. Breaks caught: children laid out 1.5 x further from the parent's centre (one
        # passes through the slope and is lost); children born 0.05 m/s faster than the parent
        # without the audit knowing (kinetic energy 3.9e-7 J above a budget of 6.1e-6 J).
        files = {"slope.stl": stl.stl_text([((0.0, -0.001, 0.012), (0.016, -0.001, 0.0), (0.016, 0.009, 0.0)),
                                            ((0.0, -0.001, 0.012), (0.016, 0.009, 0.0), (0.0, 0.009, 0.012))],
                                           "slope")}
        s = base(lx=0.016, ly=0.008, lz=0.03, boundary="f p f", floor=False)
        s += "fix smesh all mesh/surface file slope.stl type 2\n"
        s += "fix slope all wall/gran model hooke/cg tangential history/cg mesh n_meshes 1 meshes smesh scaling l2\n"
        for k, x in (("1", 0.0), ("2", 0.016)):
            s += "fix side%s all wall/gran model hooke/cg tangential history/cg primitive type 2 xplane %g " \
                 "scaling l2\n" % (k, x)
        s += fill(0.002, 0.3, 0.0135, 0.029, lx=0.016, ly=0.008).replace("block 0 0.016", "block 0.001 0.015")
        # signed distance of a centre above the slope, and the overlap with it
        c, n = 0.012 / 0.016, math.sqrt(1.0 + (0.012 / 0.016) ** 2)
        s += """
run 40000
run 0 post no
print "MCG e0 $(v_etot) $(v_pe)"
region half block INF 0.008 INF INF INF INF units box
fix fine all mcg/refine region half target 1 every 100
compute rad all property/atom radius
variable dsl atom (z-0.012+{c}*x)/{n}
variable osl atom c_rad-v_dsl
compute sl all reduce min v_dsl
compute so all reduce max v_osl
fix wb all ave/time 10 1 10 c_sl c_so c_dmax v_etot {budget} file wb.txt
run 10000
""".format(c=c, n=n, budget=BUDGET) + STATE.format(tag="after") + LEVELS.format(tag="lev")
        s = s.replace("run 40000\n", "run 40000\n" + STATE.format(tag="before"), 1)
        wd, out = H.run(s, files=files)
        e0, pe0 = H.marked(out, "e0")
        b, a = state(out, "before"), state(out, "after")
        lev = levels_of(out, "lev")
        self.assertGreater(a["nref"], 20, "the zone refined too few grains: %s" % lev)
        self.assertGreater(lev.get(2.0, 0), 20, "the zone refined the whole bed: %s" % lev)
        self.assertLessEqual(abs(a["mass"] - b["mass"]), 1e-12 * b["mass"])
        wb = series(os.path.join(wd, "wb.txt"))
        self.assertGreater(min(r[1] for r in wb), 0.0, "a centre beyond the slope")
        # the cap (1.5 % of the child's diameter) and the bed's weight on the slope
        self.assertLess(max(r[2] for r in wb) / DP, 0.015 + 0.01, "largest slope overlap %g" % max(r[2] for r in wb))
        self.assertLess(max(r[3] for r in wb) / DP, 0.015 + 0.01)
        assert_energy_budget(self, wb, 4, e0, pe0)

    def test_refined_on_a_moving_wall(self):
        # hard case: a bed of factor-2 grains on a floor that moves (LIGGGHTS' shear: the floor
        # slides along x at 0.05 m/s under a periodic box), dragged by friction for 0.12 s; then
        # every grain in the lowest 3 mm, those in sliding contact with the moving floor, is
        # refined. Asserted: no centre below the floor, its overlaps those of the cap and the
        # bed's weight, the mass kept, and the kinetic energy within its budget with the work
        # the moving floor does (sum of its forces on the grains times its velocity, integrated)
        # added to growth's and the audit's. Breaks caught: children born 0.05 m/s faster than
        # the parent without the audit knowing (2.4e-6 J above a budget of 2.2e-5 J); children
        # laid out 1.5 x further out (floor overlaps 0.19 d).
        s = base(lx=0.012, ly=0.012, lz=0.03, boundary="p p f", floor=False)
        s += "fix floor all wall/gran model hooke/cg tangential history/cg primitive type 2 zplane 0.0 " \
             "shear x 0.05 store_force yes scaling l2\n"
        s += fill(0.002, 0.3, 0.0015, 0.02)
        s += """
compute rad all property/atom radius
variable of atom c_rad-z
compute of all reduce max v_of
variable zmin equal bound(all,zmin)
compute fw all reduce sum f_force_floor[1]
variable pw equal c_fw*0.05
run 40000
""" + STATE.format(tag="before") + """
print "MCG e0 $(v_etot) $(v_pe)"
region low block INF INF INF INF INF 0.003 units box
fix fine all mcg/refine region low target 1 every 100
fix pwa all ave/time 1 1 1 v_pw ave running
variable ww equal f_pwa*(step-40000)*dt
fix wb all ave/time 10 1 10 v_zmin c_of c_dmax v_ww v_etot {budget} file wb.txt
run 10000
""".format(budget=BUDGET) + STATE.format(tag="after")
        wd, out = H.run(s)
        b, a = state(out, "before"), state(out, "after")
        e0, pe0 = H.marked(out, "e0")
        self.assertGreater(a["nref"], 20)
        self.assertLessEqual(abs(a["mass"] - b["mass"]), 1e-12 * b["mass"])
        wb = series(os.path.join(wd, "wb.txt"))
        self.assertGreater(min(r[1] for r in wb), 0.0, "a centre below the moving floor")
        self.assertLess(max(r[2] for r in wb) / DP, 0.015 + 0.01, "largest floor overlap %g" % max(r[2] for r in wb))
        self.assertLess(max(r[3] for r in wb) / DP, 0.015 + 0.01)
        assert_energy_budget(self, wb, 5, e0, pe0, work_col=4)


class RatioSixteen(unittest.TestCase):
    """Hard case 12: a grain of factor 16 (16 mm) on the floor, buried in a dense bed of
    factor-1 grains poured onto it (ratio 16 in every contact around it), then refined in
    place to factor 2 by a zone round it (16 -> 8 -> 4 -> 2, a pass every 100 steps, each
    generation refined while it still grows), with the l2 law and the relax rule at the cap
    1.5 %. Asserted: the time step passes the check for every level pair, the overlaps stay
    those of the pour and the cap, and the kinetic energy within its budget at every sample.
    Break caught: children born at their regular size instead of shrunk (the run stops: the
    overlapping children burst out through the floor). Not caught (tried): the mixed pairs'
    damping at -0.2 or 100 x its value (the pour's dissipation hides it; the unit tests of
    cg_scaling.h check those coefficients)."""

    def test_buried_sixteen_refined(self):
        s = base(lx=0.02, ly=0.02, lz=0.04, boundary="p p f") + single(1, 0.01, 0.01, 0.008, 16 * DP)
        # the fill region leaves out the big grain (and 0.5 mm round it)
        s += fill(0.001, 0.25, 0.001, 0.035, lx=0.02, ly=0.02).replace(
            "region fillr block 0 0.02 0 0.02 0.001 0.035 units box\n",
            "region fbox block 0 0.02 0 0.02 0.001 0.035 units box\n"
            "region fhole sphere 0.01 0.01 0.008 0.009 side out units box\nregion fillr intersect 2 fbox fhole\n")
        s += "run 1\nrun 0 post no\nprint \"MCG e0 $(v_etot) $(v_pe)\"\n"
        s += "fix track all ave/time 50 1 50 v_etot c_dmax f_cg[6] {budget} file track.txt\n".format(budget=BUDGET)
        s += "run 30000\n" + LEVELS.format(tag="settled") + """
region core sphere 0.01 0.01 0.008 0.0085 units box
fix ref all mcg/refine region core target 2 every 100
run 15000
""" + STATE.format(tag="after") + LEVELS.format(tag="lev")
        wd, out = H.run(s)
        self.assertNotIn("exceeds", out)
        self.assertEqual(levels_of(out, "settled").get(16.0), 1.0, "the factor-16 grain is not there")
        lev = levels_of(out, "lev")
        self.assertEqual(lev.get(2.0), 512.0, "the grain of factor 16 was not refined to 512 of factor 2: %s" % lev)
        self.assertNotIn(16.0, lev)
        tr = series(os.path.join(wd, "track.txt"))
        e0, pe0 = H.marked(out, "e0")
        settle = [r for r in tr if r[0] <= 30001]
        after = [r for r in tr if r[0] > 30001]
        # the pour: 1 mm grains falling up to 19 mm hit at up to 0.6 m/s, a linear contact's
        # peak overlap there u sqrt(m_eff / kn) ~ 1.6 % of d
        # settled: the kinetic energy of the last 5 samples of the settle against the potential
        # energy the pour gave up
        ke_rest = max(r[1] for r in settle[-5:]) / (pe0 - settle[-1][-1])  # 8.5e-4 measured
        print("peak overlap / d: settling %.4f, refining %.4f; still growing at the end %d; settled KE / PE "
              "released %.3g" % (max(r[2] for r in settle) / DP, max(r[2] for r in after) / DP, after[-1][3], ke_rest))
        self.assertLess(max(r[2] for r in settle) / DP, 0.025)
        # refining: the cap 1.5 % plus the bed's weight
        self.assertLess(max(r[2] for r in after) / DP, 0.015 + 0.01)
        assert_energy_budget(self, tr, 1, e0, pe0)


class FastAndTimestep(unittest.TestCase):
    def test_fast_grains_enter_refinement_zone(self):
        # hard case 10: grains of factor 2 at 5 m/s fly into a refinement zone and hit a wall;
        # the kinetic energy never exceeds its initial value, overlaps stay bounded
        s = base(lx=0.02, ly=0.02, lz=0.06, boundary="p p f", gravity=False, lid=True, dt=2e-6)
        for k in range(12):
            s += single(k + 1, 0.003 + 0.004 * (k % 4), 0.004 + 0.006 * (k // 4), 0.05, 0.002, vz=-5.0)
        s += """
region zone block INF INF INF INF 0 0.02 units box
fix fine all mcg/refine region zone target 1 every 5
fix track all ave/time 5 1 5 v_etot c_dmax {budget} file track.txt
run 15000
""".format(budget=BUDGET) + STATE.format(tag="after")
        wd, out = H.run(s)
        a = state(out, "after")
        tr = series(os.path.join(wd, "track.txt"))
        e0 = 12 * 0.5 * 8 * MP * 25.0
        self.assertEqual(a["nref"], 12)
        # energy comes only from the flight, growth's work and the refinements (no gravity)
        assert_energy_budget(self, tr, 1, e0, 0.0, gravity=False)
        # head-on wall impact of a 1 mm grain at 5 m/s: delta = v sqrt(m/kn)*exp(..) ~ 18%
        self.assertLess(max(r[2] for r in tr) / DP, 0.25)

    def test_l2_mixed_factors_timestep_check(self):
        # hard case 8: l2 with factors 1, 2, 4 together; every pair of levels counts: under l2
        # a 1 / 4 contact (kn = 2.5 kn_p, m_eff = 64/65 m_p) is shorter than a 1 / 1 one; a
        # time step above the fraction is warned about, naming the pair
        s = base(lz=0.03, law="l2", dt=3e-6)
        s += single(1, 0.003, 0.003, 0.01, 0.001) + single(2, 0.008, 0.008, 0.01, 0.002) + \
            single(3, 0.006, 0.006, 0.02, 0.004)
        s += "run 2000\ntimestep 2e-5\nrun 100\n"
        wd, out = H.run(s)
        pairs = {}
        for la in (1, 2, 4):
            for lb in (1, 2, 4):
                ma, mb = MP * la ** 3, MP * lb ** 3
                pairs[(min(la, lb), max(la, lb))] = math.pi * math.sqrt(ma * mb / (ma + mb) / (0.5 * (la + lb) * KN))
        (la, lb), tmin = min(pairs.items(), key=lambda kv: kv[1])
        self.assertEqual((la, lb), (1, 4))
        self.assertLess(tmin, 0.9 * pairs[(1, 1)])
        lines = [l for l in out.splitlines() if "model hooke/cg: scaling" in l and "shortest collision time" in l]
        self.assertTrue(lines)
        self.assertIn("factors 1 / 4,", lines[-1])
        self.assertAlmostEqual(float(lines[-1].split("collision time")[1].split()[0]), tmin, delta=1e-3 * tmin)
        tail = out.split("timestep 2e-5")[-1] if "timestep 2e-5" in out else out
        self.assertIn("exceeds", tail)
        self.assertIn("factors 1 / 4", [l for l in out.splitlines() if "exceeds" in l][0])


class LeftUnrefined(unittest.TestCase):
    """fix mcg/refine counts the entities that left it above its target (its vector's second
    element, and the run-end line). Break caught: the look after each exchange removed (the
    crossing grain is not counted)."""

    def crossing(self, every):
        # a grain of factor 2 at 1 m/s, no gravity, through a zone 2 mm thick (x in [8, 10]
        # mm) that it crosses in 667 steps; the lists are rebuilt every 50 steps (half the
        # skin of 0.3 mm at 3 um a step): some 13 looks while it is inside
        s = base(lx=0.03, ly=0.02, lz=0.02, boundary="f f f", gravity=False, floor=False)
        s += single(1, 0.004, 0.01, 0.01, 2 * DP, vx=1.0)
        s += """region z block 0.008 0.010 INF INF INF INF units box
fix ref all mcg/refine region z target 1 every %d
run 6000
run 0 post no
print "MCG left $(f_ref[1]) $(f_ref[2])"
""" % every
        _, out = H.run(s)
        return H.marked(out, "left"), out

    def test_grain_crossing_between_passes(self):
        (nref, nleft), out = self.crossing(100000)  # no pass while it crosses
        self.assertEqual((nref, nleft), (0.0, 1.0))
        self.assertIn("mcg/refine ref: 1 entities left the zone above its target so far", out)
        (nref, nleft), _ = self.crossing(10)  # refined on its way in: nothing leaves
        self.assertEqual((nref, nleft), (1.0, 0.0))
