"""fix mcg/factor: factors from stock insertion commands, dump, restart, MPI, bad input;
and a settled mixed-factor pile that stays at rest under every scaling law."""
import math
import os
import unittest

from mcgtools import stl, tables

import mcg_harness as H

BASE = """atom_style    granular
atom_modify   map array
boundary      p p f
newton        off
communicate   single vel yes
units         si
region        domain block 0 {lx} 0 {lx} 0 {lz} units box
create_box    2 domain
neighbor      0.0005 bin
neigh_modify  delay 0
fix  m1 all property/global kn peratomtypepair 2 {kn} 1000 1000 1000
fix  m2 all property/global kt peratomtypepair 2 1000 1000 1000 1000
fix  m3 all property/global coefficientRestitution peratomtypepair 2 {e} 0.9 0.9 0.9
fix  m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix  m5 all property/global coefficientRollingFriction peratomtypepair 2 0.1 0.1 0.1 0.1
{cgfix}
pair_style  gran model hooke/cg tangential history/cg rolling_friction cdt scaling {law}
pair_coeff  * *
timestep    2e-6
fix  floor all wall/gran model hooke/cg tangential history/cg rolling_friction cdt primitive type 2 zplane 0.0 scaling {law}
fix  grav all gravity 9.81 vector 0 0 -1
fix  integr all nve/sphere
"""

SIZES = [0.001, 0.002, 0.003, 0.001 * 2 ** (1.0 / 3.0)]


def base(law="l2", lx=0.01, lz=0.02, kn="1000", e="0.9", cgfix="fix cg all mcg/factor dp 0.001"):
    return BASE.format(law=law, lx=lx, lz=lz, kn=kn, e=e, cgfix=cgfix)


def templates(sizes):
    primes = [15485863, 15485867, 49979687, 49979693, 67867967, 67867979]
    lines = []
    for k, d in enumerate(sizes):
        lines.append("fix pts%d all particletemplate/sphere %d atom_type 1 density constant 2500 radius constant %.12g"
                     % (k, primes[k], d / 2))
    w = 1.0 / len(sizes)
    lines.append("fix pdd all particledistribution/discrete 32452843 %d %s"
                 % (len(sizes), " ".join("pts%d %.6f" % (k, w) for k in range(len(sizes)))))
    return "\n".join(lines) + "\n"


def read_dump(path):
    """{id: (type, radius, factor)} from a dump custom with columns id type radius f_cgFactor"""
    cols, rows = tables.read_dump(path)
    i, t, r, f = (cols.index(c) for c in ("id", "type", "radius", "f_cgFactor"))
    return {int(row[i]): (int(row[t]), row[r], row[f]) for row in rows}


class Factor(unittest.TestCase):
    def check_factors(self, atoms, dp=0.001):
        self.assertGreater(len(atoms), 0)
        for i, (t, r, l) in atoms.items():
            self.assertAlmostEqual(l, 2 * r / dp, delta=1e-6 * l, msg="atom %d" % i)

    def test_insert_pack_gets_factor_from_diameter(self):
        script = base() + templates(SIZES) + """
region fillr block 0 0.01 0 0.01 0.001 0.019 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd insert_every once overlapcheck yes volumefraction_region 0.2 region fillr
run 1
dump d all custom 1 atoms.dump id type radius f_cgFactor
dump_modify d format "%d %d %.15g %.15g"
run 0
print "MCG counts $(f_cg[1]) $(f_cg[2]) $(f_cg[3]) $(f_cg[4]) $(f_cg[5])"
"""
        wd, out = H.run(script)
        atoms = read_dump(os.path.join(wd, "atoms.dump"))
        self.check_factors(atoms)
        n, rep, nlev, lo, hi = H.marked(out, "counts")
        self.assertEqual(n, len(atoms))
        self.assertEqual(nlev, 4)
        self.assertAlmostEqual(lo, 1.0)
        self.assertAlmostEqual(hi, 3.0)
        # represented primary particles: sum of l^3, exact integers (1, 2, 8, 27 per grain)
        self.assertEqual(rep, sum(round((2 * r / 0.001) ** 3) for _, r, _ in atoms.values()))

    def test_insert_stream_and_rate_region(self):
        for ins in ("insert/stream", "insert/rate/region"):
            with self.subTest(ins=ins):
                if ins == "insert/stream":
                    extra = """fix face all mesh/surface file face.stl type 1
fix ins all insert/stream seed 32452867 distributiontemplate pdd nparticles 60 particlerate 30000 overlapcheck yes vel constant 0 0 -0.5 insertion_face face extrude_length 0.008
"""
                    files = {"face.stl": face_stl(0.01, 0.01)}
                else:
                    extra = """region insr block 0 0.01 0 0.01 0.012 0.019 units box
fix ins all insert/rate/region seed 32452867 distributiontemplate pdd nparticles 60 particlerate 30000 insert_every 500 overlapcheck yes vel constant 0 0 -0.5 region insr
"""
                    files = {}
                script = base() + templates(SIZES[:3]) + extra + """
run 3000
dump d all custom 1 atoms.dump id type radius f_cgFactor
dump_modify d format "%d %d %.15g %.15g"
run 0
"""
                wd, out = H.run(script, files=files)
                atoms = read_dump(os.path.join(wd, "atoms.dump"))
                self.check_factors(atoms)

    def test_create_atoms_and_set(self):
        script = base() + """
lattice sc 0.003
region lat block 0 0.009 0 0.009 0.002 0.008 units box
create_atoms 1 region lat
set group all density 2500
set group all diameter 0.002
set atom 1 diameter 0.0015
run 0
dump d all custom 1 atoms.dump id type radius f_cgFactor
dump_modify d format "%d %d %.15g %.15g"
run 0
"""
        wd, out = H.run(script)
        atoms = read_dump(os.path.join(wd, "atoms.dump"))
        self.check_factors(atoms)
        self.assertAlmostEqual(atoms[1][2], 1.5)

    def test_restart_keeps_factors(self):
        script = base() + templates(SIZES[:2]) + """
region fillr block 0 0.01 0 0.01 0.001 0.019 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd insert_every once overlapcheck yes volumefraction_region 0.2 region fillr
run 200
dump d all custom 1 before.dump id type radius f_cgFactor
dump_modify d format "%d %d %.15g %.15g"
run 0
write_restart bed.restart
"""
        wd, _ = H.run(script)
        before = read_dump(os.path.join(wd, "before.dump"))
        # the diameter alone would give other factors after the restart: it must not be used
        script2 = """atom_style granular
atom_modify map array
communicate single vel yes
newton off
read_restart bed.restart
neighbor 0.0005 bin
""" + base().split("neighbor      0.0005 bin\n", 1)[1].replace("fix  integr all nve/sphere\n", "fix integr all nve/sphere\n") + """
set group all diameter 0.0025
dump d all custom 1 after.dump id type radius f_cgFactor
dump_modify d format "%d %d %.15g %.15g"
run 0
"""
        wd, out = H.run(script2, workdir=wd)
        after = read_dump(os.path.join(wd, "after.dump"))
        self.assertEqual(set(before), set(after))
        for i in before:
            self.assertEqual(before[i][2], after[i][2], msg="atom %d" % i)

    def test_mpi_two_ranks_same_counts(self):
        script = base(lx=0.012) + templates(SIZES[:3]) + """
region fillr block 0 0.012 0 0.012 0.001 0.019 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd insert_every once overlapcheck yes volumefraction_region 0.25 region fillr
run 4000
print "MCG counts $(f_cg[1]) $(f_cg[2]) $(f_cg[3]) $(f_cg[1][2]) $(f_cg[2][2]) $(f_cg[3][2])"
print "MCG mass $(mass(all))"
"""
        _, out1 = H.run(script)
        _, out2 = H.run(script, nprocs=2)
        self.assertEqual(H.marked(out1, "counts"), H.marked(out2, "counts"))
        self.assertAlmostEqual(H.marked(out1, "mass")[0], H.marked(out2, "mass")[0], delta=1e-14)


def face_stl(lx, z):
    """the counting face: a square over the middle 90 % of the box's width at height z"""
    a, b = 0.05 * lx, 0.95 * lx
    return stl.stl_text(stl.rect(a, b, a, b, z), "face")


ONE_ATOM = "create_atoms 1 single 0.005 0.005 0.005 units box\nset atom 1 diameter 0.001 density 2500\n"


class BadInput(unittest.TestCase):
    def fails(self, script, *needles):
        if "create_atoms" not in script:
            script = script.replace("\nrun 0\n", "\n" + ONE_ATOM + "run 0\n")
        _, out = H.run(script, expect_fail=True)
        for n in needles:
            self.assertIn(n, out)

    def test_unknown_scaling(self):
        self.fails(base(law="l4") + "run 0\n", "scaling", "'l4'")

    def test_missing_property(self):
        s = base().replace("fix  m2 all property/global kt peratomtypepair 2 1000 1000 1000 1000\n", "")
        self.fails(s + "run 0\n", "kt", "hooke/cg")

    def test_missing_restitution_and_friction(self):
        s = base().replace("fix  m3 all property/global coefficientRestitution peratomtypepair 2 0.9 0.9 0.9 0.9\n", "")
        self.fails(s + "run 0\n", "coefficientRestitution")
        s = base().replace("fix  m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5\n", "")
        self.fails(s + "run 0\n", "coefficientFriction")

    def test_restitution_out_of_range(self):
        for e in ("0", "1.2", "-0.5"):
            with self.subTest(e=e):
                self.fails(base(e=e) + "run 0\n", "coefficientRestitution", "(0, 1]")

    def test_negative_stiffness(self):
        self.fails(base(kn="-5") + "run 0\n", "'kn'", "-5", ">= 0")

    def test_scaling_without_factor_fix(self):
        self.fails(base(cgfix="") + "run 0\n", "mcg/factor", "scaling l2")

    def test_scaling_off_with_coarse_grains(self):
        s = base(law="off") + "create_atoms 1 single 0.005 0.005 0.005 units box\nset atom 1 diameter 0.002 density 2500\n" \
            "create_atoms 1 single 0.005 0.005 0.0069 units box\nset atom 2 diameter 0.002 density 2500\nrun 10\n"
        self.fails(s, "scaling off", "factor 2")

    def test_sds_fric_needs_cg_tangential(self):
        s = base(law="sds-fric").replace("tangential history/cg rolling_friction cdt scaling sds-fric\npair_coeff",
                                          "tangential history rolling_friction cdt scaling sds-fric\npair_coeff")
        self.fails(s + "run 0\n", "sds-fric", "history/cg")

    def test_unknown_scaling_lists_the_laws(self):
        # breaks caught: a typo in 'scaling' reported without the valid values
        self.fails(base(law="l4") + "run 0\n", "'l4'", "'scaling' takes one of: off, l2, l3, sds, sds-fric")

    def test_second_factor_fix(self):
        # breaks caught: two fix mcg/factor under different IDs (each grew every entity)
        self.fails(base() + "fix cg2 all mcg/factor dp 0.001\nrun 0\n", "mcg/factor", "fix cg mcg/factor is defined already")

    TWO_GRAINS = ("create_atoms 1 single 0.005 0.005 0.005 units box\nset atom 1 diameter 0.004 density 2500\n"
                  "create_atoms 1 single 0.005 0.005 0.011 units box\nset atom 2 diameter 0.004 density 2500\nrun 10\n")

    def test_stock_model_with_coarse_grains(self):
        # breaks caught: stock hooke with factor-4 grains and no zone ran unscaled, silently
        stock = "fix m6 all property/global gamman peratomtypepair 2 1 1 1 1\n" \
                "fix m7 all property/global gammat peratomtypepair 2 1 1 1 1\n"
        s = base().replace("model hooke/cg tangential history/cg rolling_friction cdt scaling l2\npair_coeff",
                           "model hooke/stiffness tangential history rolling_friction cdt\npair_coeff") + stock
        self.fails(s + self.TWO_GRAINS, "pair_style gran's normal model is not hooke/cg or hertz/cg", "factor 4", "unscaled")
        s = base().replace("model hooke/cg tangential history/cg rolling_friction cdt primitive type 2 zplane 0.0 scaling l2",
                           "model hooke/stiffness tangential history rolling_friction cdt primitive type 2 zplane 0.0") + stock
        self.fails(s + self.TWO_GRAINS, "fix floor (wall/gran)", "normal model is not hooke/cg or hertz/cg", "factor 4")

    def test_wall_law_differs_from_pair(self):
        # breaks caught: pair scaling l2 with wall scaling l3 (the doc says they must agree)
        s = base().replace("zplane 0.0 scaling l2", "zplane 0.0 scaling l3")
        self.fails(s + self.TWO_GRAINS, "fix floor (wall/gran)", "'scaling l3' differs from the pair style's 'scaling l2'")

    def test_scaling_off_names_the_wall(self):
        # breaks caught: the 'scaling off' error of a wall that did not say which wall
        s = base().replace("zplane 0.0 scaling l2", "zplane 0.0 scaling off")
        self.fails(s + self.TWO_GRAINS, "(wall, fix floor)", "'scaling off'", "factor 4")

    def test_diameter_below_primary(self):
        s = base() + "create_atoms 1 single 0.005 0.005 0.005 units box\nset atom 1 diameter 0.0008 density 2500\nrun 0\n"
        self.fails(s, "mcg/factor", "below the primary diameter", "atom 1")

    def test_diameter_never_set(self):
        # create_atoms makes grains of 1 m; three of them in a 10 mm box crashed (a factor-1000
        # level overflowed the neighbour lists) before mcg/factor refused them. Break caught:
        # the box check removed (a segmentation fault or LIGGGHTS' list overflow instead)
        s = base() + "".join("create_atoms 1 single %g 0.005 0.005 units box\n" % x for x in (0.002, 0.005, 0.008))
        self.fails(s + "run 1\n", "mcg/factor", "atom 1", "diameter 1 m", "larger than the box", "set ... diameter")

    def test_sub_models_without_a_scaling(self):
        # stock cohesion sjkr has no stated CG scaling (sjkr/cg has): with a grain of factor 2
        # it is refused, naming the command (break caught: the check removed, the run goes on
        # with the cohesion unscaled); rolling epsd2 follows the scaled normal model and runs
        big = "create_atoms 1 single 0.005 0.005 0.005 units box\nset atom 1 diameter 0.002 density 2500\nrun 0\n"
        coh = "fix  m6 all property/global cohesionEnergyDensity peratomtypepair 2 1000 1000 1000 1000\n"
        pair = "model hooke/cg tangential history/cg rolling_friction cdt scaling l2\npair_coeff"
        self.fails(base().replace(pair, pair.replace("history/cg rolling", "history/cg cohesion sjkr rolling")) + coh + big,
                   "pair_style gran", "factor 2", "cohesion model has no stated scaling", "supported: off, sjkr/cg")
        _, out = H.run(base().replace(pair, pair.replace("cdt", "epsd2")) + big)
        self.assertNotIn("ERROR", out)
        wall = "history/cg rolling_friction cdt primitive type 2 zplane 0.0"
        self.fails(base().replace(wall, "history/cg cohesion sjkr rolling_friction cdt primitive type 2 zplane 0.0") + coh + big,
                   "fix floor (wall/gran)", "cohesion model has no stated scaling")
        # all of factor 1: no CG, nothing to scale, the stock sub-models run as they are
        _, out = H.run(base().replace(pair, pair.replace("cdt", "epsd2")) + ONE_ATOM + "run 10\n")
        self.assertNotIn("ERROR", out)

    def test_dp_count(self):
        self.fails(base(cgfix="fix cg all mcg/factor dp 0.001 0.001 0.001") + "run 0\n", "dp", "1 or 2")
        self.fails(base(cgfix="fix cg all mcg/factor dp -1") + "run 0\n", "dp", "> 0")
        self.fails(base(cgfix="fix cg all mcg/factor") + "run 0\n", "'dp'", "required")

    def test_growth_keywords(self):
        self.fails(base(cgfix="fix cg all mcg/factor dp 0.001 growth 0.01 growth_steps 0") + "run 0\n",
                   "growth_steps", ">= 1", "'0'")
        self.fails(base(cgfix="fix cg all mcg/factor dp 0.001 growth 0.01 growth_steps") + "run 0\n",
                   "growth_steps", "number of steps")
        self.fails(base(cgfix="fix cg all mcg/factor dp 0.001 growth 0.01 growth_spin current") + "run 0\n",
                   "mcg/factor", "keyword 'growth_spin' expects 'keep' or 'omega'", "'current'")
        self.fails(base(cgfix="fix cg all mcg/factor dp 0.001 growth 1e-3x") + "run 0\n",
                   "mcg/factor", "keyword 'growth' needs an overlap threshold", "'1e-3x'")
        self.fails(base(cgfix="fix cg all mcg/factor dp 0.001 growth 0.01 growth_every 2.5") + "run 0\n",
                   "keyword 'growth_every' needs a number of steps", "'2.5'")
        self.fails(base(cgfix="fix cg all mcg/factor dp 0.001 growth 0.7") + "run 0\n",
                   "'growth' must be in (0, 0.5), got '0.7'")


class Pile(unittest.TestCase):
    def test_settled_mixed_pile_stays_at_rest(self):
        # 1 mm and 2 mm grains (l = 1, 2) settle for 0.25 s; over the next 0.05 s the kinetic
        # energy stays below 2e-4 M g d_p (rms speed under 2% of sqrt(g d_p); M the bed mass)
        # and does not grow
        for law in ("l2", "l3", "sds", "sds-fric"):
            with self.subTest(law=law):
                script = base(law=law, lx=0.008, lz=0.016).replace("timestep    2e-6", "timestep    3e-6") + \
                    templates([0.001, 0.002]) + """
region fillr block 0 0.008 0 0.008 0.001 0.015 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd insert_every once overlapcheck yes volumefraction_region 0.3 region fillr
compute rke all erotate/sphere
variable etot equal ke+c_rke
run 83000
fix kav all ave/time 100 1 100 v_etot file ke.txt
run 17000
print "MCG state $(count(all)) $(f_cg[2])"
"""
                wd, out = H.run(script)
                n, rep = H.marked(out, "state")
                ke = [r[1] for r in H.read_table(os.path.join(wd, "ke.txt"))]
                scale = rep * 2500 * math.pi / 6 * 1e-9 * 9.81 * 1e-3
                self.assertLess(max(ke) / scale, 2e-4, msg="KE %s" % max(ke))
                half = len(ke) // 2
                self.assertLessEqual(sum(ke[half:]) / (len(ke) - half), 2.0 * sum(ke[:half]) / half + 1e-6 * scale)


if __name__ == "__main__":
    unittest.main(verbosity=2)


class Lost(unittest.TestCase):
    """An entity that leaves a closed box (boundary f f f) is reported: the run stops naming it
    (lost error, the default) or warns and goes on (lost warn), with or without MCG growth, for
    both atom maps."""

    def scene(self, lost, amap, growth):
        g = " growth 0.001" if growth else ""
        kw = " lost %s" % lost if lost else ""
        return """atom_style granular
atom_modify map {amap}
boundary f f f
newton off
communicate single vel yes
units si
region domain block 0 0.02 0 0.02 0 0.02 units box
create_box 1 domain
neighbor 0.0003 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 1000
fix m2 all property/global kt peratomtypepair 1 1000
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
fix cg all mcg/factor dp 0.001{g}{kw}
pair_style gran model hooke/cg tangential history/cg scaling l2
pair_coeff * *
timestep 2e-6
fix integr all nve/sphere
create_atoms 1 single 0.01 0.01 0.01 units box
create_atoms 1 single 0.005 0.005 0.005 units box
set atom * diameter 0.002 density 2500
set atom 1 vx 5
run 3000
print "MCG after $(count(all))"
""".format(amap=amap, g=g, kw=kw)

    def test_error_names_the_entity(self):
        for amap in ("array", "hash"):
            for growth in (False, True):
                for lost in (None, "error"):
                    with self.subTest(map=amap, growth=growth, lost=lost):
                        wd, out = H.run(self.scene(lost, amap, growth), expect_fail=True)
                        line = [l for l in out.splitlines() if "entity lost" in l]
                        self.assertTrue(line, out[-2000:])
                        self.assertIn("id 1 at (0.02", line[0])
                        self.assertIn("factor 2", line[0])

    def test_warn_goes_on(self):
        for amap in ("array", "hash"):
            with self.subTest(map=amap):
                wd, out = H.run(self.scene("warn", amap, True))
                self.assertIn("entity lost", out)
                self.assertEqual(H.marked(out, "after")[0], 1)
