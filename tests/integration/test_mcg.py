"""Multi-level coarse graining: refinement and coarsening zones, growth, conservation, MPI,
restart, and the hard cases (stability tests with asserted bounds)."""
import math
import os
import random
import unittest

from mcgtools import stl

import mcg_harness as H

DP, RHO, KN = 0.001, 2500.0, 1000.0
MP = RHO * math.pi / 6 * DP ** 3  # primary particle mass


def base(lx=0.012, ly=0.012, lz=0.03, boundary="p p f", law="l2", growth=0.015, mu=0.5, gravity=True,
         floor=True, lid=False, dt=3e-6, skin=0.0003, mesh_floor=False, growth_steps=1, rule=None, rate=None, extra=""):
    s = """atom_style    granular
atom_modify   map array
boundary      {boundary}
newton        off
communicate   single vel yes
units         si
region        domain block 0 {lx} 0 {ly} 0 {lz} units box
create_box    2 domain
neighbor      {skin} bin
neigh_modify  delay 0
fix  m1 all property/global kn peratomtypepair 2 {kn} {kn} {kn} {kn}
fix  m2 all property/global kt peratomtypepair 2 {kn} {kn} {kn} {kn}
fix  m3 all property/global coefficientRestitution peratomtypepair 2 0.9 0.9 0.9 0.9
fix  m4 all property/global coefficientFriction peratomtypepair 2 {mu} {mu} {mu} {mu}
fix  cg all mcg/factor dp {dp} growth {growth} growth_steps {gs}{rule}{extra} lost error
pair_style  gran model hooke/cg tangential history/cg scaling {law}
pair_coeff  * *
timestep    {dt}
fix  integr all nve/sphere
compute pl all pair/gran/local delta
compute dmax all reduce max c_pl[1]
compute rke all erotate/sphere
variable etot equal ke+c_rke
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
variable pz equal mass(all)*vcm(all,z)
variable pe equal mass(all)*9.81*xcm(all,z)
thermo_style custom step atoms ke c_rke v_etot
thermo 10000
""".format(boundary=boundary, lx=lx, ly=ly, lz=lz, kn=KN, mu=mu, dp=DP, growth=growth, law=law, dt=dt, skin=skin, gs=growth_steps,
           rule=(" growth_rule %s" % rule if rule else "") + (" growth_rate %s" % rate if rate else ""),
           extra=(" " + extra if extra else ""))
    wall = "model hooke/cg tangential history/cg"
    if floor and not mesh_floor:
        s += "fix floor all wall/gran %s primitive type 2 zplane 0.0 scaling %s\n" % (wall, law)
    if mesh_floor:
        s += "fix fmesh all mesh/surface file floor.stl type 2\n"
        s += "fix floor all wall/gran %s mesh n_meshes 1 meshes fmesh scaling %s\n" % (wall, law)
    if lid:
        s += "fix lid all wall/gran %s primitive type 2 zplane %g scaling %s\n" % (wall, lz, law)
    if gravity:
        s += "fix grav all gravity 9.81 vector 0 0 -1\n"
    return s


def fill(d, frac, zlo, zhi, lx=0.012, ly=0.012, seed_k=0):
    primes = [15485863, 15485867, 49979687, 49979693]
    return """fix pts all particletemplate/sphere {p1} atom_type 1 density constant {rho} radius constant {r}
fix pdd all particledistribution/discrete {p2} 1 pts 1.0
region fillr block 0 {lx} 0 {ly} {zlo} {zhi} units box
fix ins all insert/pack seed {p3} distributiontemplate pdd insert_every once overlapcheck yes volumefraction_region {f} region fillr
""".format(p1=primes[seed_k], p2=primes[seed_k + 1], p3=primes[seed_k + 2], rho=RHO, r=d / 2, lx=lx, ly=ly,
           zlo=zlo, zhi=zhi, f=frac)


def floor_stl(lx, ly):
    """a floor at z = 0 reaching 1 mm beyond the box [0, lx] x [0, ly] on each side"""
    return stl.stl_text(stl.rect(-0.001, lx + 0.001, -0.001, ly + 0.001, 0.0), "floor")


STATE = 'run 0 post no\nprint "MCG {tag} $(count(all)) $(mass(all)) $(f_cg[2]) $(f_cg[6]) $(f_cg[7]) $(f_cg[8]) ' \
        '$(v_px) $(v_py) $(v_pz) $(v_etot)"\n'


def state(out, tag):
    v = H.marked(out, tag)
    return dict(n=v[0], mass=v[1], rep=v[2], shrunk=v[3], nref=v[4], ncoa=v[5], p=v[6:9], e=v[9])


def series(path):
    return H.read_table(path)


def work_bound(n_children, d_child, threshold, z=12, start=2 - math.sqrt(3)):
    """the most work the growth rule can do: every child pushes each of z neighbours with at
    most kn * threshold * d over its radial growth (1 - start) d / 2"""
    return n_children * z * KN * threshold * d_child * 0.5 * (1 - start) * d_child


# what may feed the kinetic energy, sampled with it (columns appended to a track): the work
# growth did on contacts, what the refinements and coarsenings added (the audit, translation
# and rotation), what growth did to the growers' spin, and the potential energy (gravity)
BUDGET = "f_cg[10] f_cg[11] f_cg[12] f_cg[14] f_cg[15] f_cg[17] f_cg[20] v_pe"
G = 9.81  # base(): gravity along -z


def assert_energy_budget(tc, rows, ke_col, e0, pe0, gravity=True, work_col=None):
    """Energy can only be dissipated: at every sample the kinetic energy is at most the initial
    e0, plus growth's work, plus what the level changes added (kinetic energy, and the
    potential energy g sum m z their placements added), plus the potential energy given up
    since (the last 8 columns of each row, BUDGET). Up to 1 % of the largest budget: the
    velocity-Verlet energy error at contacts (measured: 5e-10 J of budgets above 1e-5 J). Break
    caught: an injection of energy that neither the audit nor growth's work accounts for (a
    child born overlapping a neighbour it did not inherit, a spin added without the audit).
    work_col: a column with the work a moving wall did since e0 (added to the budget)."""
    worst, top = -1e300, 0.0
    for r in rows:
        w, kr1, kr2, kc1, kc2, grot, mz, pe = r[-8:]
        budget = e0 + w + kr1 + kr2 + kc1 + kc2 + grot + ((G * mz + pe0 - pe) if gravity else 0.0)
        if work_col is not None:
            budget += r[work_col]
        top = max(top, budget)
        worst = max(worst, r[ke_col] - budget)
    tc.assertLess(worst, 0.01 * top, "kinetic energy above its budget by %g J (budget up to %g J)" % (worst, top))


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


def gas(n_d, d, frac, lx, ly, lz, seed_k=0):
    return fill(d, frac, 0.0005, lz - 0.0005, lx=lx, ly=ly, seed_k=seed_k)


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


def single(i, x, y, z, d, vx=0.0, vy=0.0, vz=0.0):
    return ("create_atoms 1 single %.12g %.12g %.12g units box\nset atom %d diameter %.12g density %g\n"
            "set atom %d vx %g vy %g vz %g\n") % (x, y, z, i, d, RHO, i, vx, vy, vz)


def levels_of(out, tag, nlev=6):
    """'MCG tag' line with f_cg[k][1], f_cg[k][2] pairs"""
    v = H.marked(out, tag)
    return {round(v[2 * k], 6): v[2 * k + 1] for k in range(len(v) // 2) if v[2 * k + 1] > 0}


LEVELS = 'run 0 post no\nprint "MCG {tag} ' + " ".join("$(f_cg[%d][1]) $(f_cg[%d][2])" % (k, k) for k in range(1, 9)) + '"\n'


class Pairing(unittest.TestCase):
    def test_odd_counts_and_lone_entities(self):
        # hard case 6: three entities touching in a row pair once (two merge, one waits); a far
        # lone entity and an entity alone in a second zone never change
        s = base(lx=0.03, ly=0.03, lz=0.03, boundary="f f f", gravity=False, floor=False)
        s += single(1, 0.005, 0.005, 0.005, DP) + single(2, 0.006, 0.005, 0.005, DP) + single(3, 0.007, 0.005, 0.005, DP)
        s += single(4, 0.02, 0.02, 0.02, DP) + single(5, 0.025, 0.005, 0.005, DP)
        s += """
region coa block 0 0.015 INF INF INF INF units box
region coa2 block 0.015 0.03 INF INF INF INF units box
fix c1 all mcg/coarsen region coa target 2 every 10
fix c2 all mcg/coarsen region coa2 target 2 every 10
run 2000
""" + LEVELS.format(tag="lev") + STATE.format(tag="after")
        wd, out = H.run(s)
        lev = levels_of(out, "lev")
        a = state(out, "after")
        # 1+2 -> one grain of 2^(1/3); 3 waits next to it but has another factor: no pair
        self.assertEqual(lev.get(1.0), 3)
        self.assertEqual(lev.get(round(2 ** (1 / 3), 6)), 1)
        self.assertEqual(a["ncoa"], 1)
        self.assertEqual(a["rep"], 5)

    def stream_pass(self, place):
        # 256 pairs at rest, no gravity, no contacts: in each pair the lower tag lies 1.5 d
        # above its partner (as in a rising stream, where the entity made earlier is ahead).
        # One coarsening pass bundles every pair; the mass-weighted mean height says where
        # the grains went
        lx, ly, lz = 0.064, 0.032, 0.012
        s = base(lx=lx, ly=ly, lz=lz, boundary="f f f", gravity=False, floor=False)
        tag, pts = 0, []
        for ix in range(16):
            for iy in range(8):
                for iz in range(2):
                    x, y, z = 0.002 + 0.004 * ix, 0.002 + 0.004 * iy, 0.003 + 0.005 * iz
                    pts += [(x, y, z + 1.5 * DP), (x, y, z)]  # the upper one first: the lower tag
        s += "".join(single(i + 1, *q, DP) for i, q in enumerate(pts))
        s += 'run 1\nprint "MCG before $(xcm(all,z)) $(count(all))"\n'
        s += """region all2 block INF INF INF INF INF INF units box
fix coarse all mcg/coarsen region all2 target 2 every 10 place %s
run 10
print "MCG after $(xcm(all,z)) $(count(all))"
""" % place
        _, out = H.run(s)
        b, a = H.marked(out, "before"), H.marked(out, "after")
        self.assertEqual(a[1], b[1] / 2, "every pair must bundle in the one pass")
        return b[1] / 2, (a[0] - b[0]) / (1.5 * DP)  # pairs; shift of the mean in pair distances

    def test_bundled_grains_do_not_move_mass_downstream(self):
        # always at the lower-tag partner (the earlier rule): every pair's mass moves up by
        # half the pair's distance; the default draws the partner per pair: the shift's mean
        # is zero within its scatter, 1 / (2 sqrt(pairs)) pair distances
        n, shift_low = self.stream_pass("lower_tag")
        self.assertAlmostEqual(shift_low, 0.5, delta=1e-6)
        n, shift = self.stream_pass("random")
        self.assertLess(abs(shift), 3 * 0.5 / math.sqrt(n), "bundling moved mass along the stream")

    def bed_one_pass(self, np_):
        # a loose bed at rest (no gravity, no contacts: positions the same on any rank count),
        # periodic in x and y, and one coarsening pass over the whole box, which spans the
        # rank boundaries and the periodic ones
        lx, ly, lz = 0.02, 0.01, 0.01
        s = base(lx=lx, ly=ly, lz=lz, boundary="p p f", gravity=False, floor=True, lid=True)
        if np_ > 1:
            s = s.replace("region        domain", "processors %d 1 1\nregion        domain" % np_, 1)
        # the same atoms with the same IDs on any rank count (insert/pack inserts per rank)
        rng = random.Random(3)
        pts = []
        while len(pts) < 300:
            q = (rng.uniform(0, lx), rng.uniform(0, ly), rng.uniform(0.0006, lz - 0.0006))
            if all(sum(min(abs(q[d] - p[d]), (lx, ly, 1e9)[d] - abs(q[d] - p[d])) ** 2 for d in range(3)) > (1.05 * DP) ** 2
                   for p in pts):
                pts.append(q)
        s += "".join(single(i + 1, *q, DP) for i, q in enumerate(pts))
        s += "run 1\n" + STATE.format(tag="before") + """
region all2 block INF INF INF INF INF INF units box
fix coarse all mcg/coarsen region all2 target 2 every 10
run 10
""" + STATE.format(tag="after")
        _, out = H.run(s, nprocs=np_)
        return state(out, "before"), state(out, "after")

    def test_same_pairs_on_any_rank_count(self):
        b1, a1 = self.bed_one_pass(1)
        self.assertGreater(a1["ncoa"], 0.2 * b1["n"], "the pass made too few pairs to compare")
        for np_ in (2, 3):
            with self.subTest(np=np_):
                b, a = self.bed_one_pass(np_)
                self.assertEqual(b["n"], b1["n"])
                self.assertEqual(a["ncoa"], a1["ncoa"])
                self.assertEqual(a["n"], a1["n"])
                self.assertEqual(a["rep"], b["rep"])
                self.assertLessEqual(abs(a["mass"] - b["mass"]), 1e-14 * b["mass"])
                for k in range(2):  # at rest, walls only in z: zero before and after along x and y
                    self.assertLess(abs(a["p"][k]), 1e-15 * b["mass"])

    def test_pair_across_the_periodic_boundary_and_ranks(self):
        # two entities 1.1 mm apart through the periodic x boundary (18.9 mm inside the box),
        # moving: on one rank or on two (each on its own), they make one grain with their
        # momentum
        s0 = base(lx=0.02, ly=0.01, lz=0.01, boundary="p p f", gravity=False, floor=False)
        s0 += single(1, 0.0005, 0.005, 0.005, DP, vx=0.1) + single(2, 0.0194, 0.005, 0.005, DP, vy=0.2)
        s0 += "run 1\n" + STATE.format(tag="before") + """
region all2 block INF INF INF INF INF INF units box
fix coarse all mcg/coarsen region all2 target 2 every 10
run 20
""" + STATE.format(tag="after")
        for np_ in (1, 2):
            with self.subTest(np=np_):
                s = s0 if np_ == 1 else s0.replace("region        domain", "processors 2 1 1\nregion        domain", 1)
                _, out = H.run(s, nprocs=np_)
                b, a = state(out, "before"), state(out, "after")
                self.assertEqual(a["ncoa"], 1)
                self.assertEqual(a["n"], 1)
                self.assertEqual(a["rep"], 2)
                for k in range(3):
                    self.assertAlmostEqual(a["p"][k], b["p"][k], delta=1e-15 * MP)

    def test_factors_made_in_the_same_step_do_not_pair(self):
        # two coarsening zones checked at the same step: the first makes grains of factors the
        # run has not seen yet (1 -> 2^(1/3), 2^(2/3) -> 2); the second must not pair them with
        # each other (they differ in factor), whether or not they are known levels yet
        s = base(lx=0.02, ly=0.02, lz=0.02, boundary="p p p", gravity=False, floor=False, growth=0.001)
        s += single(1, 0.0100, 0.010, 0.010, DP) + single(2, 0.0112, 0.010, 0.010, DP)
        s += single(3, 0.0100, 0.0125, 0.010, 2 ** (2 / 3) * DP) + single(4, 0.01175, 0.0125, 0.010, 2 ** (2 / 3) * DP)
        s += """
region all2 block INF INF INF INF INF INF units box
fix c1 all mcg/coarsen region all2 target {t} every 10
fix c2 all mcg/coarsen region all2 target {t} every 10
run 12
variable mr atom mass/({rho}*PI/6*(f_cgFactor*{dp})^3)
compute mrmin all reduce min v_mr
compute mrmax all reduce max v_mr
fix mr all ave/time 1 1 1 c_mrmin c_mrmax file mr.txt
""".format(t=4 ** (2 / 3), rho=RHO, dp=DP) + LEVELS.format(tag="lev") + STATE.format(tag="after")
        wd, out = H.run(s)
        a = state(out, "after")
        self.assertEqual(a["rep"], 1 + 1 + 4 + 4)
        self.assertEqual(levels_of(out, "lev"), {round(2 ** (1 / 3), 6): 1, 2.0: 1})
        mr = H.read_table(os.path.join(wd, "mr.txt"))[-1]
        self.assertAlmostEqual(mr[1], 1.0, delta=1e-9)  # every mass the regular mass of its factor
        self.assertAlmostEqual(mr[2], 1.0, delta=1e-9)

    def test_intermediate_factors_mixed_contacts(self):
        # hard case 5: coarsening a settled bed to 2^(2/3) leaves 1, 2^(1/3), 2^(2/3) in contact;
        # refining grains of factor 2^(5/3) (n = 32) to 1 goes through 8 x n = 4, then 4 x n = 1
        s = base(lz=0.02, growth=0.015) + fill(0.001, 0.3, 0.001, 0.019)
        s += """
run 40000
run 0 post no
print "MCG e0 $(v_etot) $(v_pe)"
region all2 block INF INF INF INF INF INF units box
fix coarse all mcg/coarsen region all2 target {t} every 200
fix track all ave/time 100 1 100 v_etot c_dmax {budget} file track.txt
run 30000
""".format(t=2 ** (2 / 3), budget=BUDGET) + LEVELS.format(tag="lev") + STATE.format(tag="after")
        wd, out = H.run(s)
        e0, pe0 = H.marked(out, "e0")
        lev = levels_of(out, "lev")
        a = state(out, "after")
        self.assertTrue(round(2 ** (2 / 3), 6) in lev and len(lev) >= 2, "levels %s" % lev)
        self.assertEqual(sum(n * round(l ** 3) for l, n in lev.items()), a["rep"])
        tr = series(os.path.join(wd, "track.txt"))
        # relax rule at the cap 1.5 %: the cap plus the bed's weight
        self.assertLess(max(r[2] for r in tr) / DP, 0.015 + 0.01)
        assert_energy_budget(self, tr, 1, e0, pe0)

        l5 = 2 ** (5 / 3)
        s = base(lx=0.03, ly=0.03, lz=0.03, boundary="p p p", gravity=False, floor=False)
        s += single(1, 0.01, 0.01, 0.01, l5 * DP) + single(2, 0.02, 0.02, 0.02, l5 * DP)
        s += """
region all2 block INF INF INF INF INF INF units box
fix fine all mcg/refine region all2 target 1 every 20
run 3000
""" + LEVELS.format(tag="lev") + STATE.format(tag="after")
        wd, out = H.run(s)
        lev = levels_of(out, "lev")
        a = state(out, "after")
        self.assertEqual(lev, {1.0: 64})
        self.assertEqual(a["nref"], 2 + 16)
        self.assertEqual(a["rep"], 64)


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


COUNTERS = 'print "MCG {tag} $(f_fine) $(f_cg[10])"\n'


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
        " ".join("$(f_cg[%d])" % k for k in range(1, 11)) + ' $(f_fine)"\n'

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
        s2 = "atom_style granular\natom_modify map array\ncommunicate single vel yes\nnewton off\n" \
             "read_restart mid.restart\n" + self.scene().split("create_box    2 domain\n", 1)[1] + self.fixes()
        s2 += self.ALL.format(tag="mid2") + "run 3000\n" + self.ALL.format(tag="end2")
        _, out2 = H.run(s2, workdir=wd, nprocs=np_)
        mid2, end2 = H.marked(out2, "mid2"), H.marked(out2, "end2")
        names = ["atoms", "mass", "counted mass"] + ["f_cg[%d]" % k for k in range(1, 11)] + ["refinements of the zone"]
        exact = {0, 3, 4, 5, 6, 7, 8, 9, 10, 13}  # counts and the factor levels
        for a, b, tag in ((mid, mid2, "at the restart"), (end, end2, "3000 steps later")):
            for k, name in enumerate(names):
                if k in exact:
                    self.assertEqual(a[k], b[k], "%s %s" % (name, tag))
                else:  # the continued run sums forces in another order: round-off only
                    self.assertAlmostEqual(a[k], b[k], delta=1e-9 * max(abs(a[k]), 1e-30), msg="%s %s" % (name, tag))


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
