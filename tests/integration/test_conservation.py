"""Conservation through level changes: a bed cycling through a coarsening and a refinement
zone, momentum to round-off, zones across processor and periodic boundaries."""
import os
import unittest

import mcg_harness as H
from mcg_scenes import base, fill, STATE, state, series


class Conservation(unittest.TestCase):
    """Hard case 4 and the conservation laws: a bed cycling through a coarsening and a
    refinement zone; mass, momentum and represented particles exact."""

    def cycle_script(self, nsteps, periodic_z=True):
        lx, ly, lz = 0.03, 0.01, 0.01
        s = base(lx=lx, ly=ly, lz=lz, boundary="p p p" if periodic_z else "p p f", gravity=False,
                 floor=not periodic_z, lid=not periodic_z, mu=0.3)
        s += fill(0.001, 0.3, 0.0005 if not periodic_z else 0.0, lz - (0.0005 if not periodic_z else 0.0), lx=lx, ly=ly)
        s += """
run 1
velocity all set 0.3 0 0 sum yes units box
run 1000
region coa block 0 0.01 INF INF INF INF units box
region ref block 0.02 0.03 INF INF INF INF units box
fix coarse all mcg/coarsen region coa target 2 every 50
fix fine all mcg/refine region ref target 1 every 50
""" + STATE.format(tag="before") + """
fix track all ave/time 1000 1 1000 f_cg[1] f_cg[2] f_cg[7] f_cg[8] v_px v_py v_pz file track.txt
variable zmin equal bound(all,zmin)
variable zmax equal bound(all,zmax)
fix zb all ave/time 100 1 100 v_zmin v_zmax file zb.txt
run {n}
""".format(n=nsteps) + STATE.format(tag="after")
        return s

    def test_cycle_walls_1e5_steps(self):
        wd, out = H.run(self.cycle_script(100000, periodic_z=False))
        b, a = state(out, "before"), state(out, "after")
        tr = series(os.path.join(wd, "track.txt"))
        self.assertGreater(a["nref"], 50, "the bed did not cycle through the refinement zone")
        self.assertGreater(a["ncoa"], 50, "the bed did not cycle through the coarsening zone")
        self.assertLessEqual(abs(a["mass"] - b["mass"]) / b["mass"], 1e-12)
        for row in tr:
            self.assertEqual(row[2], b["rep"], "represented primary particles changed at step %d" % row[0])
        zb = series(os.path.join(wd, "zb.txt"))
        self.assertGreater(min(r[1] for r in zb), 0.0, "an entity centre below the floor")
        self.assertLess(max(r[2] for r in zb), 0.01, "an entity centre above the lid")

    def test_momentum_exact_periodic(self):
        # no walls, no gravity: the pair forces and every MCG operation conserve momentum
        wd, out = H.run(self.cycle_script(20000, periodic_z=True))
        b, a = state(out, "before"), state(out, "after")
        self.assertGreater(a["nref"] + a["ncoa"], 20)
        pscale = b["mass"] * 0.3
        for k in range(3):
            self.assertLess(abs(a["p"][k] - b["p"][k]) / pscale, 1e-12, "momentum component %d" % k)
        self.assertLessEqual(abs(a["mass"] - b["mass"]) / b["mass"], 1e-12)
        self.assertEqual(a["rep"], b["rep"])

    def test_mpi_zone_across_processor_boundary(self):
        # hard case 7: zones span the processor boundaries (x split in 2 or 3)
        for np_ in (2, 3):
            with self.subTest(np=np_):
                s = self.cycle_script(20000, periodic_z=True).replace(
                    "region        domain", "processors %d 1 1\nregion        domain" % np_, 1)
                wd, out = H.run(s, nprocs=np_)
                b, a = state(out, "before"), state(out, "after")
                self.assertGreater(a["nref"] + a["ncoa"], 20)
                self.assertLessEqual(abs(a["mass"] - b["mass"]) / b["mass"], 1e-12)
                self.assertEqual(a["rep"], b["rep"])
                for k in range(3):
                    self.assertLess(abs(a["p"][k] - b["p"][k]) / (b["mass"] * 0.3), 1e-12)

    def test_zone_across_periodic_boundary(self):
        # hard case 9: a refinement zone made of two blocks at both ends of the periodic x range
        s = self.cycle_script(20000, periodic_z=True).replace(
            "region ref block 0.02 0.03 INF INF INF INF units box",
            "region ref1 block 0.025 0.03 INF INF INF INF units box\n"
            "region ref2 block 0 0.003 INF INF INF INF units box\nregion ref union 2 ref1 ref2 units box").replace(
            "region coa block 0 0.01 INF INF INF INF units box", "region coa block 0.008 0.018 INF INF INF INF units box")
        wd, out = H.run(s)
        b, a = state(out, "before"), state(out, "after")
        self.assertGreater(a["nref"], 10)
        self.assertLessEqual(abs(a["mass"] - b["mass"]) / b["mass"], 1e-12)
        self.assertEqual(a["rep"], b["rep"])
        for k in range(3):
            self.assertLess(abs(a["p"][k] - b["p"][k]) / (b["mass"] * 0.3), 1e-12)
