"""The zone fixes' set-up and bookkeeping: bad input, inherited properties, grains an outlet
has marked, atom IDs, the order of fixes."""
import unittest

import mcg_harness as H
from mcg_scenes import base, fill, floor_stl, STATE, state, single


class BadInput(unittest.TestCase):
    def fails(self, tail, *needles, pre=""):
        s = base(lz=0.02, growth=0.015) + pre + single(1, 0.006, 0.006, 0.005, 0.002) + tail + "run 10\n"
        _, out = H.run(s, expect_fail=True)
        for n in needles:
            self.assertIn(n, out)

    def test_unknown_region(self):
        self.fails("fix f all mcg/refine region nowhere target 1 every 10\n", "mcg/refine", "unknown region 'nowhere'")

    def test_target_below_one(self):
        self.fails("region r block INF INF INF INF INF INF units box\nfix f all mcg/coarsen region r target 0.5 every 10\n",
                   "'target' must be >= 1, got '0.5'")
        self.fails("region r block INF INF INF INF INF INF units box\nfix f all mcg/coarsen region r target two every 10\n",
                   "mcg/coarsen", "keyword 'target' needs a factor, got 'two'")
        self.fails("region r block INF INF INF INF INF INF units box\nfix f all mcg/coarsen region r target 2 every 10 search 0\n",
                   "'search' must be > 0, got '0'")
        self.fails("region r block INF INF INF INF INF INF units box\nfix f all mcg/coarsen region r target 2 every 10 place first\n",
                   "mcg/coarsen", "keyword 'place' expects 'random' or 'lower_tag', got 'first'")

    def test_unreachable_target(self):
        self.fails("region r block INF INF INF INF INF INF units box\nfix f all mcg/refine region r target 3 every 10\n",
                   "target factor 3 cannot be reached", "factor 2")

    def test_zone_that_can_do_nothing(self):
        # breaks caught: 'mcg/refine target 8' over factor-4 grains, 'mcg/coarsen target 2'
        # over them, accepted without a word
        s = base(lz=0.02, growth=0.015) + single(1, 0.006, 0.006, 0.005, 0.004) + \
            "region r block INF INF INF INF INF INF units box\nfix rz all mcg/refine region r target 8 every 10\n" \
            "fix cz all mcg/coarsen region r target 2 every 10\nrun 10\n"
        _, out = H.run(s)
        self.assertIn("fix rz mcg/refine: target 8 cannot refine any factor present (4 to 4)", out)
        self.assertIn("fix cz mcg/coarsen: target 2 cannot coarsen any factor present (4 to 4)", out)
        s = base(lz=0.02, growth=0.015) + single(1, 0.006, 0.006, 0.005, 0.004) + \
            "region r block INF INF INF INF INF INF units box\nfix rz all mcg/refine region r target 2 every 10\nrun 10\n"
        _, out = H.run(s)
        self.assertNotIn("cannot refine", out)

    def test_timestep_checked_for_zone_targets(self):
        # breaks caught: the time step checked only once a zone has made its level. A factor-4
        # grain far from a zone with target 1: l2 collision time of two l = 1 grains 7.1e-5 s,
        # dt 2e-5 s is fine for l = 4 but not for the l = 1 the zone will make
        s = base(lz=0.02, growth=0.015, dt=2e-5) + single(1, 0.006, 0.006, 0.012, 0.004) + \
            "region r block INF INF INF INF INF 0.001 units box\nfix rz all mcg/refine region r target 1 every 10\nrun 10\n"
        _, out = H.run(s)
        self.assertIn("time step 2e-05 exceeds 0.1 of the shortest collision time", out)
        self.assertIn("(to be made by a zone)", out)
        self.assertNotIn("refinements so far changed", out)  # nothing was refined yet

    def test_bad_orientation(self):
        r = "region r block INF INF INF INF INF INF units box\nfix f all mcg/refine region r target 1 every 10 "
        self.fails(r + "orient sideways\n", "mcg/refine", "'orient' expects 'axes' or 'random'", "sideways")
        self.fails(r + "orient random seed 12x\n", "mcg/refine", "keyword 'seed' needs a positive integer, got '12x'")
        self.fails(r + "orient random seed -3\n", "mcg/refine", "'seed' must be >= 1, got '-3'")
        self.fails(r + "seed 7\n", "mcg/refine", "'seed' is only used with 'orient random'")
        self.fails(r + "spin fast\n", "mcg/refine", "'spin' expects 'paper' or 'rigid'", "fast")
        self.fails(r.replace("mcg/refine region r target 1 every 10", "mcg/adapt every 10 lmax 2 lmin 1 width 0.01") + "spin fast\n",
                   "mcg/adapt", "'spin' expects 'paper' or 'rigid'", "fast")

    def test_needs_growth(self):
        s = base(lz=0.02).replace("growth 0.015", "") + single(1, 0.006, 0.006, 0.005, 0.002) + \
            "region r block INF INF INF INF INF INF units box\nfix f all mcg/refine region r target 1 every 10\nrun 10\n"
        _, out = H.run(s, expect_fail=True)
        self.assertIn("growth", out)

    def test_needs_factor_fix_and_cg_model(self):
        s = "".join(l + "\n" for l in base(lz=0.02).splitlines() if "mcg/factor" not in l).replace(
            "scaling l2", "scaling off") + single(1, 0.006, 0.006, 0.005, 0.001) + \
            "region r block INF INF INF INF INF INF units box\nfix f all mcg/refine region r target 1 every 10\nrun 10\n"
        _, out = H.run(s, expect_fail=True)
        self.assertIn("mcg/factor", out)
        s = base(lz=0.02).replace("model hooke/cg tangential history/cg scaling l2", "model hooke/stiffness tangential history") + \
            "fix m6 all property/global gamman peratomtypepair 2 1 1 1 1\nfix m7 all property/global gammat peratomtypepair 2 1 1 1 1\n" + \
            single(1, 0.006, 0.006, 0.005, 0.001) + \
            "region r block INF INF INF INF INF INF units box\nfix f all mcg/refine region r target 1 every 10\nrun 10\n"
        _, out = H.run(s, expect_fail=True)
        self.assertIn("CG-aware contact model", out)

    def test_overlapping_zones_refinement_wins(self):
        # documented priority: where a coarsening zone (target 2) overlaps a refinement zone
        # (target 1), nothing is coarsened inside the refinement zone. A grain bundled above
        # that settles into the zone is refined once it has grown: growth rate 0.1 % of the
        # diameter per collision time, so that all have grown by the check (at the default
        # 0.03 % one may still be growing there)
        s = base(lz=0.02, rate=0.001) + fill(0.001, 0.3, 0.001, 0.019) + """
run 20000
region all2 block INF INF INF INF INF INF units box
region low block INF INF INF INF INF 0.004 units box
fix coarse all mcg/coarsen region all2 target 2 every 100
fix fine all mcg/refine region low target 1 every 100
run 20000
group lowg region low
compute fm lowg reduce max f_cgFactor
compute fa all reduce max f_cgFactor
thermo_style custom step c_fm c_fa
run 0 post no
print "MCG low $(count(lowg)) $(c_fm) $(c_fa)"
"""
        wd, out = H.run(s)
        n, fmax_low, fmax_all = H.marked(out, "low")
        self.assertGreater(n, 0)
        self.assertEqual(fmax_low, 1.0)
        self.assertGreater(fmax_all, 1.5, "nothing was coarsened outside the refinement zone")


class Inheritance(unittest.TestCase):
    def test_properties_groups_and_type_are_inherited(self):
        # a per-atom property (fix property/atom) and a group: children copy the parent's,
        # a merged grain takes the mass-weighted mean and the union of groups
        s = base(lx=0.03, ly=0.03, lz=0.03, boundary="p p p", gravity=False, floor=False)
        s += "fix tr all property/atom tracer scalar yes no no 0.0\n"
        s += single(1, 0.010, 0.010, 0.010, 0.002) + single(2, 0.020, 0.020, 0.020, 0.001) + \
            single(3, 0.0210, 0.020, 0.020, 0.001)
        s += """
run 0 post no
set atom 1 property/atom tracer 7.0
set atom 2 property/atom tracer 2.0
set atom 3 property/atom tracer 4.0
group marked id 1 2
region left block 0 0.015 INF INF INF INF units box
region right block 0.015 0.03 INF INF INF INF units box
fix fine all mcg/refine region left target 1 every 10
fix coarse all mcg/coarsen region right target 2 every 10
run 15
compute tmin all reduce min f_tr
compute tmax all reduce max f_tr
variable nm equal count(marked)
thermo_style custom step atoms c_tmin c_tmax v_nm
run 0 post no
print "MCG inh $(count(all)) $(c_tmin) $(c_tmax) $(count(marked)) $(count(all,left)) $(count(marked,left))"
"""
        wd, out = H.run(s)
        n, tmin, tmax, nmarked, nleft, nmarked_left = H.marked(out, "inh")
        self.assertEqual(n, 9)               # 8 children + 1 merged grain
        self.assertEqual(nleft, 8)
        self.assertEqual(nmarked_left, 8)    # children keep the parent's group
        self.assertEqual(nmarked, 9)         # the merged grain: union of its partners' groups
        self.assertAlmostEqual(tmax, 7.0)    # children copy the value
        self.assertAlmostEqual(tmin, 3.0)    # equal masses: (2 + 4) / 2


class Outlet(unittest.TestCase):
    """Grains of factor 2 fall through a deleting outlet (fix massflow/mesh delete_atoms yes)
    that lies inside a refinement zone checked every step: an atom the outlet marked is never
    refined (the outlet would look up a tag that no longer exists), and mass in the box plus
    mass deleted is the initial mass, with no entity lost."""

    def test_marked_atoms_are_left_alone(self):
        for order in ("zone_first", "outlet_first"):
            with self.subTest(order=order):
                s = base(lz=0.03, boundary="p p f", floor=False).replace(
                    "region        domain block 0 0.012 0 0.012 0 0.03", "region        domain block 0 0.012 0 0.012 -0.01 0.03")
                s += fill(0.002, 0.25, 0.004, 0.029)
                # the zone starts at the outlet plane: a grain is in it the step the outlet marks it
                zone = "region zone block INF INF INF INF INF 0.0 units box\nfix fine all mcg/refine region zone target 1 every 1\n"
                outlet = ("fix omesh all mesh/surface file outlet.stl type 2\n"
                          "fix flow all massflow/mesh mesh omesh vec_side 0 0 -1 count once delete_atoms yes\n")
                s += "run 1\n" + STATE.format(tag="before")
                s += (zone + outlet) if order == "zone_first" else (outlet + zone)
                s += "run 40000\n" + STATE.format(tag="after") + 'print "MCG flow $(f_flow[1]) $(f_cg[7])"\n'
                wd, out = H.run(s, files={"outlet.stl": floor_stl(0.012, 0.012)})
                b, a = state(out, "before"), state(out, "after")
                m_out, nref = H.marked(out, "flow")
                self.assertGreater(m_out, 0.3 * b["mass"], "too little went through the outlet to test it")
                # the grains are marked as they enter the zone: none is refined
                self.assertLess(abs(a["mass"] + m_out - b["mass"]), 1e-12 * b["mass"])


class OutletExits(unittest.TestCase):
    """What the deleting outlets take, and the part of it that left still shrunk (f_cg[21],
    f_cg[22], the run-end line, a warning above 5 %), against an independent tally: grains of
    factor 2 fall through a refinement zone into the outlet; the lists are built every step, so
    an atom is deleted in the step the outlet marks it, with the radius it had at the end of the
    step before, which a dump of every atom near the outlet plane gives. Break caught: shrunk
    judged at 0.9 of the regular radius (share 0.043 for 0.146). An outlet defined before fix
    mcg/factor deletes before the count: a warning says so. test_restart holds the sums across
    a restart."""

    def dump_tally(self, path):
        last, frames, final = {}, 0, set()
        with open(path) as f:
            lines = f.read().split("ITEM: TIMESTEP\n")[1:]
        for block in lines:
            rows = block.split("ITEM: ATOMS")[1].split("\n")[1:]
            frames += 1
            final = set()
            for r in rows:
                v = r.split()
                if len(v) == 4:
                    last[int(v[0])] = (float(v[1]), float(v[2]), float(v[3]))
                    final.add(int(v[0]))
        gone = [last[t] for t in last if t not in final]  # deleted by the outlet before the end
        mass = sum(m for m, r, l in gone)
        shrunk = [(m, r, l) for m, r, l in gone if r < 0.5 * l * 0.001 * (1 - 1e-12)]
        return mass, sum(m for m, r, l in shrunk), len(shrunk), len(gone), frames

    def test_shrunk_share_against_a_dump(self):
        for np_ in (1, 2):
            with self.subTest(np=np_):
                self.check(np_)

    def check(self, np_):
        s = base(lz=0.03, boundary="p p f", floor=False, rate=0.0001).replace(
            "region        domain block 0 0.012 0 0.012 0 0.03", "region        domain block 0 0.012 0 0.012 -0.01 0.03")
        s += "neigh_modify delay 0 every 1 check no\n" + fill(0.002, 0.35, 0.004, 0.029) + "run 1\n"
        s += ("variable m0 equal mass(all)\nvariable m0k equal ${m0}\n"
              "region zone block INF INF INF INF INF 0.008 units box\n"
              "fix fine all mcg/refine region zone target 1 every 50\n"
              "fix omesh all mesh/surface file outlet.stl type 2\n"
              "fix flow all massflow/mesh mesh omesh vec_side 0 0 -1 count once delete_atoms yes\n"
              "dump near all custom 1 near.dump id mass radius f_cgFactor\n"
              "dump_modify near thresh z < 0.0002 thresh z > -0.0002 format \"%d %.17g %.17g %.17g\"\n"
              "run 25000\n"
              'print "MCG exits $(f_cg[21]) $(f_cg[22]) $(v_m0k) $(mass(all)) $(f_flow[1])"\n')
        wd, out = H.run(s, files={"outlet.stl": floor_stl(0.012, 0.012)}, nprocs=np_)
        deleted, share, m0, m1, counted = H.marked(out, "exits")
        mass, smass, nshrunk, ngone, frames = self.dump_tally(wd + "/near.dump")
        print("%d rank(s): deleted %.4g kg (%d entities), shrunk %.4g kg (%d entities): share %.4f" % (
            np_, mass, ngone, smass, nshrunk, share))
        self.assertGreater(nshrunk, 10, "too few shrunk entities left through the outlet to test the count")
        self.assertLess(nshrunk, ngone, "every entity left shrunk: the count cannot tell grown from shrunk")
        self.assertAlmostEqual(deleted, m0 - m1, delta=1e-12 * m0)  # what left the box
        self.assertAlmostEqual(deleted, mass, delta=1e-12 * m0)
        self.assertAlmostEqual(share, smass / mass, delta=1e-12)
        self.assertIn("the outlets deleted %.4g kg so far" % deleted, out)
        self.assertIn("(%d entities) still shrunk" % nshrunk, out)
        if share > 0.05:
            self.assertIn("of the mass through the outlets left still shrunk", out)
        else:
            self.assertNotIn("of the mass through the outlets left still shrunk", out)

    def test_outlet_before_the_factor_fix_is_named(self):
        # an outlet defined before fix mcg/factor deletes before it can look: a warning, not a
        # share of zero
        s = base(lz=0.03, boundary="p p f", floor=False).replace(
            "region        domain block 0 0.012 0 0.012 0 0.03", "region        domain block 0 0.012 0 0.012 -0.01 0.03")
        head, tail = s.split("fix  cg all mcg/factor", 1)
        s = head + ("fix omesh all mesh/surface file outlet.stl type 2\n"
                    "fix flow all massflow/mesh mesh omesh vec_side 0 0 -1 count once delete_atoms yes\n"
                    "fix  cg all mcg/factor") + tail
        s += fill(0.002, 0.25, 0.004, 0.029) + "run 12000\n"
        wd, out = H.run(s, files={"outlet.stl": floor_stl(0.012, 0.012)})
        self.assertIn("define fix mcg/factor before fix massflow/mesh", out)


class Tags(unittest.TestCase):
    """Atom IDs only grow under MCG and are 32-bit: running out of them is an error naming the
    cause, never a wrap-around (an entity with ID 2147483640 refined into 8 needs IDs beyond
    2^31 - 1). The hash map works with the MCG fixes."""

    def test_overflow_is_refused(self):
        data = """LIGGGHTS data file

1 atoms
2 atom types

0 0.02 xlo xhi
0 0.02 ylo yhi
0 0.02 zlo zhi

Atoms

2147483640 1 0.002 2500 0.01 0.01 0.01
"""
        s = base(lx=0.02, ly=0.02, lz=0.02, boundary="f f f", gravity=False, floor=False)
        s = s.replace("atom_modify   map array", "atom_modify   map hash")
        s = s.replace("region        domain block 0 0.02 0 0.02 0 0.02 units box\ncreate_box    2 domain\n",
                      "read_data data.grain\n")
        s += """run 1
region zone block INF INF INF INF INF INF units box
fix ref all mcg/refine region zone target 1 every 10
run 100
"""
        wd, out = H.run(s, files={"data.grain": data}, expect_fail=True)
        self.assertIn("atom IDs would exceed the largest ID 2147483647", out)


class FixOrder(unittest.TestCase):
    """A zone defined before the first run comes before LIGGGHTS' contact-history fix in the
    fix list. LIGGGHTS 3.8 runs every contacthistory fix first in pre_exchange whatever the
    order (Modify::list_init_pre_exchange), and the zones' deletions carry the per-atom
    histories with avec->copy: the run is the same, to the last digit, wherever the zone
    stands."""

    def run_order(self, zone_first):
        s = base(lz=0.03, mu=0.5) + fill(0.002, 0.3, 0.001, 0.029)
        zone = "region zr block INF INF INF INF INF 0.012 units box\nfix fine all mcg/refine region zr target 1 every 100\n"
        if zone_first:
            s += zone + "run 1\n"
        else:
            s += "run 1\n" + zone
        s += "run 30000\n" + STATE.format(tag="after") + \
            'variable xs equal xcm(all,x)\nvariable ws equal c_rke\nprint "MCG digits ${xs} ${ws} ${etot}"\n'
        wd, out = H.run(s)
        return state(out, "after"), H.marked(out, "digits")

    def test_zone_before_or_after_the_first_run(self):
        a, da = self.run_order(True)
        b, db = self.run_order(False)
        self.assertGreater(a["nref"], 0)
        self.assertEqual(a["n"], b["n"])
        self.assertEqual(a["nref"], b["nref"])
        self.assertEqual(da, db)
