"""How entities made by the MCG zones inherit per-atom properties (fix property/atom):
intensive ones are copied to children and mass-weighted on merges, extensive ones (declared
with fix mcg/factor 'extensive', or LIGGGHTS' own heat flux and source) are split by mass and
summed, LIGGGHTS' bookkeeping is left at its default."""
import unittest

from mcgtools import stl

import mcg_harness as H
import mcg_scenes as M

# one factor-2 grain (atom 1) refined into 8 children in the left half; two primaries (atoms
# 2 and 3, atom 3 twice as dense: twice the mass) bundled into one grain in the right half
THREE = M.single(1, 0.010, 0.010, 0.010, 0.002) + M.single(2, 0.020, 0.020, 0.020, 0.001) + \
    M.single(3, 0.0210, 0.020, 0.020, 0.001) + "set atom 3 density %g\n" % (2 * M.RHO)
ZONES = """region left block 0 0.015 INF INF INF INF units box
region right block 0.015 0.03 INF INF INF INF units box
fix fine all mcg/refine region left target 1 every 10
fix coarse all mcg/coarsen region right target 2 every 10
"""


def box(extensive=""):
    s = M.base(lx=0.03, ly=0.03, lz=0.03, boundary="p p p", gravity=False, floor=False)
    if extensive:
        s = s.replace(" lost error\n", " lost error extensive %s\n" % extensive)
    return s


def sums(tag, props):
    """'MCG tag' line: count, min, max, sum of each property over the children (region
    left) and the value on the merged grain (region right)"""
    s = "group L region left\ngroup R region right\n"
    cols = ["$(count(L))", "$(count(R))", "$(mass(L))", "$(mass(R))"]
    for p in props:
        s += ("compute %s_lmin L reduce min f_%s\ncompute %s_lmax L reduce max f_%s\n"
              "compute %s_lsum L reduce sum f_%s\ncompute %s_r R reduce sum f_%s\n") % ((p, p) * 4)
        cols += ["$(c_%s_lmin)" % p, "$(c_%s_lmax)" % p, "$(c_%s_lsum)" % p, "$(c_%s_r)" % p]
    # computes printed between runs must be current: all of them in the thermo output
    s += "thermo_style custom step atoms " + " ".join(c[2:-1] for c in cols[4:]) + "\n"
    return s + 'run 0 post no\nprint "MCG %s %s"\n' % (tag, " ".join(cols))


def parse(out, tag, props):
    v = H.marked(out, tag)
    r = dict(nl=v[0], nr=v[1], ml=v[2], mr=v[3])
    for k, p in enumerate(props):
        r[p] = dict(min=v[4 + 4 * k], max=v[5 + 4 * k], sum=v[6 + 4 * k], merged=v[7 + 4 * k])
    return r


def inherit_line(out):
    lines = [l for l in out.splitlines() if l.startswith("mcg/factor: new entities inherit")]
    if not lines:
        raise AssertionError("no 'mcg/factor: new entities inherit' line in the output")
    return lines[-1]


class Extensive(unittest.TestCase):
    def test_user_extensive_is_split_and_summed(self):
        # 'heat' declared extensive: the 8 children of a grain carrying 1 carry 1/8 each,
        # summing to 1; partners carrying 1 and 2 give 3. 'coat' (intensive): the children
        # copy 0.3, the merged grain gets the mass-weighted mean (0.2 m + 0.5 2m) / 3m = 0.4
        s = box(extensive="heat")
        s += "fix heat all property/atom heat scalar yes no no 0.0\n"
        s += "fix coat all property/atom coat scalar yes no no 0.0\n"
        s += THREE + """run 0 post no
set atom 1 property/atom heat 1.0
set atom 2 property/atom heat 1.0
set atom 3 property/atom heat 2.0
set atom 1 property/atom coat 0.3
set atom 2 property/atom coat 0.2
set atom 3 property/atom coat 0.5
""" + M.STATE.format(tag="before") + ZONES + "run 15\n" + M.STATE.format(tag="after") + sums("p", ["heat", "coat"])
        _, out = H.run(s)
        b, a = M.state(out, "before"), M.state(out, "after")
        self.assertEqual((a["nref"], a["ncoa"]), (1, 1))
        self.assertAlmostEqual(a["mass"], b["mass"], delta=1e-14 * b["mass"])
        r = parse(out, "p", ["heat", "coat"])
        self.assertEqual((r["nl"], r["nr"]), (8, 1))
        self.assertAlmostEqual(r["heat"]["sum"], 1.0, places=14)
        self.assertAlmostEqual(r["heat"]["min"], 0.125, places=14)
        self.assertAlmostEqual(r["heat"]["max"], 0.125, places=14)
        self.assertAlmostEqual(r["heat"]["merged"], 3.0, places=14)
        self.assertEqual(r["coat"]["min"], 0.3)
        self.assertEqual(r["coat"]["max"], 0.3)
        self.assertAlmostEqual(r["coat"]["merged"], 0.4, places=14)
        line = inherit_line(out)
        self.assertIn("intensive: coat", line)
        self.assertIn("extensive: heat", line)

    def test_repeated_keyword_and_list(self):
        # 'extensive a b' and 'extensive a extensive b' are the same; the list ends at the
        # next keyword
        for ext in ("h1 h2", "h1 extensive h2", "h1 h2 max_levels 16"):
            with self.subTest(extensive=ext):
                s = box(extensive=ext)
                s += "fix h1 all property/atom h1 scalar yes no no 0.0\nfix h2 all property/atom h2 vector yes no no 0.0 0.0\n"
                s += THREE + """run 0 post no
set atom 1 property/atom h1 8.0
set atom 2 property/atom h1 1.0
set atom 3 property/atom h1 2.0
""" + ZONES + "run 15\n" + sums("p", ["h1"])
                _, out = H.run(s)
                r = parse(out, "p", ["h1"])
                self.assertAlmostEqual(r["h1"]["max"], 1.0, places=14)
                self.assertAlmostEqual(r["h1"]["merged"], 3.0, places=14)
                self.assertIn("extensive: h1 h2", inherit_line(out))

    def test_heat_gran_flux_and_source(self):
        # fix heat/gran: Temp is intensive, heatFlux and heatSource (powers per atom) are
        # extensive. The temperature is held (integrate stop) so that only inheritance acts.
        s = box()
        s += """fix tc all property/global thermalConductivity peratomtype 1.0 1.0
fix cap all property/global thermalCapacity peratomtype 1000.0 1000.0
fix heat all heat/gran initial_temperature 300.0
fix_modify ste_heattransfer integrate stop
"""
        s += THREE + """run 0 post no
set atom 1 property/atom Temp 350.0
set atom 2 property/atom Temp 300.0
set atom 3 property/atom Temp 400.0
set atom 1 property/atom heatSource 1.0
set atom 2 property/atom heatSource 1.0
set atom 3 property/atom heatSource 2.0
""" + ZONES + "run 15\n" + sums("p", ["Temp", "heatSource"])
        _, out = H.run(s)
        r = parse(out, "p", ["Temp", "heatSource"])
        self.assertEqual((r["nl"], r["nr"]), (8, 1))
        self.assertEqual(r["Temp"]["min"], 350.0)
        self.assertEqual(r["Temp"]["max"], 350.0)
        self.assertAlmostEqual(r["Temp"]["merged"], (300.0 + 2 * 400.0) / 3, places=10)
        self.assertAlmostEqual(r["heatSource"]["sum"], 1.0, places=14)
        self.assertAlmostEqual(r["heatSource"]["max"], 0.125, places=14)
        self.assertAlmostEqual(r["heatSource"]["merged"], 3.0, places=14)
        line = inherit_line(out)
        self.assertIn("intensive: Temp", line)
        self.assertRegex(line, r"extensive: (\S+ )*heatFlux heatSource")
        self.assertRegex(line, r"reset: (\S+ )*directionalHeatFlux")


def face_stl(lx, z):
    """the counting face: a square over the middle 90 % of the box's width at height z"""
    a, b = 0.05 * lx, 0.95 * lx
    return stl.stl_text(stl.rect(a, b, a, b, z), "face")


class Bookkeeping(unittest.TestCase):
    def test_grain_refined_while_insert_stream_moves_it(self):
        # fix insert/stream moves an inserted grain along its insertion path (its per-atom
        # release data) until it reaches the face. A grain refined on that path: its
        # children are free entities at their own positions (a copy of the release data
        # would put all 8 on the parent's path, on top of each other)
        s = M.base(lx=0.012, ly=0.012, lz=0.06, floor=True, gravity=False)
        s += M.fill(0.002, 0.1, 0.0, 0.0).split("region fillr")[0]
        s += """fix face all mesh/surface file face.stl type 1
fix ins all insert/stream seed 32452867 distributiontemplate pdd nparticles 1 particlerate 1000 overlapcheck yes vel constant 0 0 -0.2 insertion_face face extrude_length 0.02
run 1
""" + M.STATE.format(tag="before") + """region zone block INF INF INF INF INF INF units box
fix fine all mcg/refine region zone target 1 every 10
run 200
variable dx equal bound(all,xmax)-bound(all,xmin)
variable dy equal bound(all,ymax)-bound(all,ymin)
variable dz equal bound(all,zmax)-bound(all,zmin)
run 0 post no
print "MCG spread $(count(all)) ${dx} ${dy} ${dz}"
"""
        _, out = H.run(s, files={"face.stl": face_stl(0.012, 0.03)})
        self.assertEqual(M.state(out, "before")["n"], 1)
        n, dx, dy, dz = H.marked(out, "spread")
        self.assertEqual(n, 8)
        # the children of the paper's pattern sit at +-R/2 around the parent's centre
        for d in (dx, dy, dz):
            self.assertAlmostEqual(d / 0.001, 1.0, delta=0.2)
        self.assertRegex(inherit_line(out), r"reset: (\S+ )*release_fix_insert_stream")

    def test_mesh_neighbour_count_is_reset(self):
        # grains resting on a mesh floor are refined: the mesh neighbour count
        # (n_neighs_mesh_<mesh>, an integer in a double's bits, which sizes the atom's mesh
        # contact history) is LIGGGHTS bookkeeping: reset, never copied or averaged; so are
        # the primitive wall's contact history and the massflow counter's flag is a state
        files = {"floor.stl": M.floor_stl(0.012, 0.012)}
        s = M.base(boundary="f p f", mesh_floor=True, lz=0.02) + \
            "fix side all wall/gran model hooke/cg tangential history/cg primitive type 2 xplane 0.0 scaling l2\n" + \
            "fix side2 all wall/gran model hooke/cg tangential history/cg primitive type 2 xplane 0.012 scaling l2\n" + \
            "fix flow all massflow/mesh mesh fmesh vec_side 0 0 -1\n" + \
            M.fill(0.002, 0.3, 0.001, 0.019)
        s += """run 20000
""" + M.STATE.format(tag="before") + """region all2 block INF INF INF INF INF INF units box
fix fine all mcg/refine region all2 target 1 every 100
fix coarse all mcg/coarsen region all2 target 2 every 100
run 5000
""" + M.STATE.format(tag="after")
        _, out = H.run(s, files=files)
        b, a = M.state(out, "before"), M.state(out, "after")
        self.assertGreater(a["nref"], 50)
        self.assertAlmostEqual(a["mass"], b["mass"], delta=1e-12 * b["mass"])
        line = inherit_line(out)
        self.assertRegex(line, r"reset: (\S+ )*n_neighs_mesh_fmesh")
        self.assertRegex(line, r"reset: (\S+ )*history_side history_side2")
        self.assertRegex(line, r"state: massflow_flow")


class BadInput(unittest.TestCase):
    def fails(self, extensive, pre, *needles):
        s = box(extensive=extensive) + pre + M.single(1, 0.010, 0.010, 0.010, 0.002) + "run 10\n"
        _, out = H.run(s, expect_fail=True)
        for n in needles:
            self.assertIn(n, out)

    def test_unknown_id(self):
        self.fails("nosuch", "", "mcg/factor", "'extensive'", "no fix property/atom with ID 'nosuch'")

    def test_no_id(self):
        s = M.base().replace(" lost error\n", " extensive lost error\n") + "run 10\n"
        _, out = H.run(s, expect_fail=True)
        self.assertIn("mcg/factor", out)
        self.assertIn("'extensive' needs the ID", out)

    def test_not_a_property(self):
        self.fails("m1", "", "mcg/factor", "'m1' is a fix property/global, not a fix property/atom")

    def test_factor_itself(self):
        self.fails("cgFactor", "", "mcg/factor", "'cgFactor' is the CG factor itself")

    def test_bookkeeping(self):
        files = {"floor.stl": M.floor_stl(0.03, 0.03)}
        pre = ("fix fmesh all mesh/surface file floor.stl type 2\n"
               "fix floor all wall/gran model hooke/cg tangential history/cg mesh n_meshes 1 meshes fmesh scaling l2\n")
        s = box(extensive="n_neighs_mesh_fmesh") + pre + M.single(1, 0.010, 0.010, 0.010, 0.002) + "run 10\n"
        _, out = H.run(s, files=files, expect_fail=True)
        self.assertIn("mcg/factor", out)
        self.assertIn("'n_neighs_mesh_fmesh' is LIGGGHTS bookkeeping", out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
