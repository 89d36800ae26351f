"""Restart with MCG: shrunk state and statistics kept, a continued discharge equal to an
uninterrupted one, a restart at a zone pass on three ranks."""
import unittest

import mcg_harness as H
from mcg_scenes import base, fill, floor_stl, STATE, state, single, levels_of, LEVELS, COUNTERS


class Restart(unittest.TestCase):
    def test_restart_keeps_shrunk_state_and_statistics(self):
        s = base(lz=0.03) + fill(0.002, 0.3, 0.001, 0.029)
        s += """
run 30000
region all2 block INF INF INF INF INF INF units box
fix fine all mcg/refine region all2 target 1 every 100
run 160
""" + STATE.format(tag="before") + LEVELS.format(tag="levb") + COUNTERS.format(tag="cb") + \
            "write_restart mid.restart\n"
        wd, out = H.run(s)
        b = state(out, "before")
        self.assertGreater(b["shrunk"], 0, "nothing shrunk at the restart point")
        s2 = "atom_style granular\natom_modify map array\ncommunicate single vel yes\nnewton off\n" \
             "read_restart mid.restart\n" + base().split("create_box    2 domain\n", 1)[1].replace(
                 "fix  grav all", "fix  grav all") + """
region all2 block INF INF INF INF INF INF units box
fix fine all mcg/refine region all2 target 1 every 100
""" + STATE.format(tag="after") + LEVELS.format(tag="leva") + COUNTERS.format(tag="ca")
        wd, out2 = H.run(s2, workdir=wd)
        a = state(out2, "after")
        # the zone's counter and the growth work continue
        self.assertEqual(H.marked(out2, "ca"), H.marked(out, "cb"))
        self.assertGreater(H.marked(out, "cb")[1], 0.0)
        for k in ("n", "rep", "shrunk", "nref", "ncoa"):
            self.assertEqual(a[k], b[k], k)
        self.assertAlmostEqual(a["mass"], b["mass"], delta=1e-15)
        self.assertEqual(levels_of(out, "levb"), levels_of(out2, "leva"))


class RestartDischarge(unittest.TestCase):
    """A bed of factor 2 falling through a refinement zone into a deleting outlet, stopped
    while children are still growing and restarted, equals the uninterrupted run at the same
    step: atom count, represented primaries, counted mass and every fix mcg/factor output."""

    ALL = 'run 0 post no\nprint "MCG {tag} $(count(all)) $(mass(all)) $(f_flow[1]) ' + \
        " ".join("$(f_cg[%d])" % k for k in range(1, 11)) + ' $(f_fine) $(f_cg[21]) $(f_cg[22])"\n'

    def scene(self):
        s = base(lz=0.03, boundary="p p f", floor=False).replace(
            "region        domain block 0 0.012 0 0.012 0 0.03", "region        domain block 0 0.012 0 0.012 -0.01 0.03")
        return s

    def fixes(self):
        return ("region zone block INF INF INF INF INF 0.012 units box\n"
                "fix fine all mcg/refine region zone target 1 every 50\n"
                "fix omesh all mesh/surface file outlet.stl type 2\n"
                "fix flow all massflow/mesh mesh omesh vec_side 0 0 -1 count once delete_atoms yes\n")

    def test_continued_run_equals_uninterrupted(self):
        for np_ in (1, 2):
            with self.subTest(np=np_):
                self.check(np_)

    def test_restart_at_a_zone_pass_on_three_ranks(self):
        # hard case 11: the restart at step 11000, a step of the zone's passes (every 50), on 3
        # ranks: the children that pass made are growing at the restart, and the continued run
        # equals the uninterrupted one. Break caught: a restart that forgets the step of the
        # last growth look (growth work off by 6e-4 after 3000 steps). A pass repeated at the
        # continued run's setup would not be: it finds what the pass before the restart did.
        self.check(3, before=10999)

    def check(self, np_, before=9000):
        s = self.scene() + fill(0.002, 0.25, 0.004, 0.029) + "run 1\n" + self.fixes()
        s += "run %d\n" % before + self.ALL.format(tag="mid") + "write_restart mid.restart\n"
        s += "run 3000\n" + self.ALL.format(tag="end")
        wd, out = H.run(s, files={"outlet.stl": floor_stl(0.012, 0.012)}, nprocs=np_)
        mid, end = H.marked(out, "mid"), H.marked(out, "end")
        # the restart point: grains already left, children are growing, the outlet is busy
        self.assertGreater(mid[2], 0.0, "nothing went through the outlet before the restart")
        self.assertGreater(mid[8], 0, "nothing was growing at the restart")
        self.assertGreater(end[2], mid[2], "nothing went through the outlet after the restart")
        self.assertGreater(end[9], mid[9], "no refinement after the restart")
        self.assertGreater(mid[14], 0.0, "the outlet deleted nothing before the restart")
        s2 = "atom_style granular\natom_modify map array\ncommunicate single vel yes\nnewton off\n" \
             "read_restart mid.restart\n" + self.scene().split("create_box    2 domain\n", 1)[1] + self.fixes()
        s2 += self.ALL.format(tag="mid2") + "run 3000\n" + self.ALL.format(tag="end2")
        _, out2 = H.run(s2, workdir=wd, nprocs=np_)
        mid2, end2 = H.marked(out2, "mid2"), H.marked(out2, "end2")
        names = ["atoms", "mass", "counted mass"] + ["f_cg[%d]" % k for k in range(1, 11)] + ["refinements of the zone"] + \
            ["mass the outlet deleted (f_cg[21])", "its share still shrunk (f_cg[22])"]
        exact = {0, 3, 4, 5, 6, 7, 8, 9, 10, 13}  # counts and the factor levels
        for a, b, tag in ((mid, mid2, "at the restart"), (end, end2, "3000 steps later")):
            for k, name in enumerate(names):
                if k in exact:
                    self.assertEqual(a[k], b[k], "%s %s" % (name, tag))
                else:  # the continued run sums forces in another order: round-off only
                    self.assertAlmostEqual(a[k], b[k], delta=1e-9 * max(abs(a[k]), 1e-30), msg="%s %s" % (name, tag))
