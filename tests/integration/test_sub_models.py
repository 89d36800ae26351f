"""Sub-models under per-entity factors: cohesion sjkr/cg (the cohesive force per law against
an independent evaluation, the pull-off force and its scaling with l) and rolling_friction
epsd2 (rolling on a plane decelerating at the model's rate), with hooke/cg and hertz/cg."""
import math
import os
import unittest

import mcg_harness as H

DP, RHO = 0.001, 2500.0
YM, NU, KN = 1.0e7, 0.3, 1000.0
K_COH = 2.0e4   # cohesion energy density of the primaries [J/m^3]


def mass(l):
    return RHO * math.pi / 6.0 * (l * DP) ** 3


def header(law, model, dt=1e-6, rolling="", cohesion="cohesion sjkr/cg", mur=0.0):
    mat = ("fix  m1 all property/global youngsModulus peratomtype {y} {y}\n"
           "fix  m2 all property/global poissonsRatio peratomtype {nu} {nu}\n" if model == "hertz/cg" else
           "fix  m1 all property/global kn peratomtypepair 2 {k} {k} {k} {k}\n"
           "fix  m2 all property/global kt peratomtypepair 2 {k} {k} {k} {k}\n").format(y=YM, nu=NU, k=KN)
    return """atom_style    granular
atom_modify   map array
boundary      f f f
newton        off
communicate   single vel yes
units         si
region        domain block -0.05 0.05 -0.05 0.5 -0.05 0.05 units box
create_box    2 domain
neighbor      0.0005 bin
neigh_modify  delay 0
{mat}fix  m3 all property/global coefficientRestitution peratomtypepair 2 0.9 0.9 0.9 0.9
fix  m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix  m5 all property/global cohesionEnergyDensity peratomtypepair 2 {kc} {kc} {kc} {kc}
fix  m6 all property/global coefficientRollingFriction peratomtypepair 2 {mur} {mur} {mur} {mur}
fix  cg all mcg/factor dp {dp}
pair_style  gran model {model} tangential history/cg {cohesion} {rolling} scaling {law}
pair_coeff  * *
timestep    {dt}
""".format(mat=mat, kc=K_COH, mur=mur, dp=DP, model=model, cohesion=cohesion, rolling=rolling, law=law, dt=dt)


def law_stiffness(law, l):
    """the linear laws' stiffness factor and Hertz's modulus factor"""
    return (l if law == "l2" else l ** 3), (1.0 if law == "l2" else l ** 2.5)


def k_coh(law, la, lb):
    """the cohesion energy density of a contact: k_p s(l) / l per factor (l2: 1, l3: l^2), the
    mean of the two for a mixed pair"""
    def f(l):
        return law_stiffness(law, l)[0] / l
    return 0.5 * (f(la) + f(lb)) * K_COH


def lens_area(r, r1, r2):
    """the area of the circle in which two spheres intersect (centre distance r)"""
    a2 = (4 * r * r * r1 * r1 - (r * r - r2 * r2 + r1 * r1) ** 2) / (4 * r * r)
    return math.pi * a2


def net_force(law, model, la, lb, delta):
    """the attraction (positive) of a static contact at overlap delta, written out independently"""
    r1, r2 = la * DP / 2, lb * DP / 2
    rs = r1 * r2 / (r1 + r2)
    coh = k_coh(law, la, lb) * lens_area(r1 + r2 - delta, r1, r2)
    if model == "hertz/cg":
        es = 0.5 * (law_stiffness(law, la)[1] + law_stiffness(law, lb)[1]) * YM / (2 * (1 - NU * NU))
        el = 4.0 / 3.0 * es * math.sqrt(rs * delta) * delta
    else:
        el = 0.5 * (law_stiffness(law, la)[0] + law_stiffness(law, lb)[0]) * KN * delta
    return coh - el


def dump_fx(path):
    """{id: fx} of the atoms of a dump custom 'id fx' (step 0)"""
    fx, atoms = {}, False
    for line in open(path):
        if line.startswith("ITEM:"):
            atoms = line.startswith("ITEM: ATOMS")
            continue
        if atoms:
            i, f = line.split()
            fx[int(i)] = float(f)
    return fx


def static_forces(law, model, la, lb, deltas):
    """pairs (la, lb) side by side at the given overlaps, at rest: the force on the second grain
    of each pair along +x (attraction: negative) at step 0"""
    r1, r2 = la * DP / 2, lb * DP / 2
    s = header(law, model)
    for k, d in enumerate(deltas):
        y = 0.006 * k
        s += ("create_atoms 1 single 0 {y} 0 units box\nset atom {i} diameter {d1} density {rho}\n"
              "create_atoms 1 single {x} {y} 0 units box\nset atom {j} diameter {d2} density {rho}\n").format(
            y=y, x=r1 + r2 - d, i=2 * k + 1, j=2 * k + 2, d1=2 * r1, d2=2 * r2, rho=RHO)
    s += "dump d all custom 1 forces.txt id fx\ndump_modify d format \"%d %.16g\"\nrun 0\n"
    wd, out = H.run(s)
    fx = dump_fx(os.path.join(wd, "forces.txt"))
    return [-fx[2 * k + 2] for k in range(len(deltas))], out


class Cohesion(unittest.TestCase):
    def test_force_per_law_and_pair(self):
        # the net force of static contacts at overlaps from 0.1 % to 3 % of the smaller
        # diameter against k_l A - F_elastic written out here: k_l = k_p under l2 and l^2 k_p
        # under l3, the mean for a mixed pair, A the lens area of the actual radii. Breaks
        # caught: k unscaled under l3 (8 x off for a 2-2 pair), the regular radius of one side
        # for both in A
        for model in ("hooke/cg", "hertz/cg"):
            for law in ("l2", "l3"):
                for la, lb in ((1.0, 1.0), (2.0, 2.0), (1.0, 4.0)):
                    with self.subTest(model=model, law=law, la=la, lb=lb):
                        deltas = [f * min(la, lb) * DP for f in (0.001, 0.003, 0.01, 0.03)]
                        got, _ = static_forces(law, model, la, lb, deltas)
                        for d, g in zip(deltas, got):
                            want = net_force(law, model, la, lb, d)
                            scale = k_coh(law, la, lb) * lens_area(la * DP / 2 + lb * DP / 2 - d, la * DP / 2, lb * DP / 2)
                            self.assertAlmostEqual(g, want, delta=1e-9 * scale + 1e-12)

    def test_pull_off_scales_with_the_law(self):
        # the pull-off force (the largest attraction) of a Hertz pair: (2 pi^3 / 3) k^3 R*^2 / E*^2
        # in the small-overlap limit; under l2 it grows as l^2, under l3 as l^3, as the
        # elastic forces do (the balance of cohesion and elasticity of the primary pair kept)
        pull = {}
        for law in ("l2", "l3"):
            for l in (1.0, 2.0):
                r = l * DP / 2
                es = law_stiffness(law, l)[1] * YM / (2 * (1 - NU * NU))
                k = k_coh(law, l, l)
                d_star = (math.pi * k * math.sqrt(r / 2) / es) ** 2
                deltas = [d_star * (0.5 + 0.02 * i) for i in range(51)]
                got, _ = static_forces(law, "hertz/cg", l, l, deltas)
                pull[law, l] = max(got)
                closed = 2 * math.pi ** 3 / 3 * k ** 3 * (r / 2) ** 2 / es ** 2
                with self.subTest(law=law, l=l):
                    self.assertAlmostEqual(pull[law, l] / closed, 1.0, delta=0.01)
        self.assertAlmostEqual(pull["l2", 2.0] / pull["l2", 1.0], 4.0, delta=0.02)
        self.assertAlmostEqual(pull["l3", 2.0] / pull["l3", 1.0], 8.0, delta=0.04)

    def test_scaling_off_is_stock_sjkr(self):
        # sjkr/cg with scaling off and every factor 1 gives stock sjkr's force, bit for bit
        deltas = [1e-6, 1e-5, 3e-5]
        cg, _ = static_forces("off", "hertz/cg", 1.0, 1.0, deltas)
        s = header("off", "hertz/cg").replace("model hertz/cg tangential history/cg cohesion sjkr/cg  scaling off",
                                              "model hertz tangential history cohesion sjkr")
        self.assertIn("model hertz tangential history cohesion sjkr\n", s)
        r = DP / 2
        for k, d in enumerate(deltas):
            s += ("create_atoms 1 single 0 {y} 0 units box\nset atom {i} diameter {dd} density {rho}\n"
                  "create_atoms 1 single {x} {y} 0 units box\nset atom {j} diameter {dd} density {rho}\n").format(
                y=0.006 * k, x=2 * r - d, i=2 * k + 1, j=2 * k + 2, dd=DP, rho=RHO)
        s += "dump d all custom 1 forces.txt id fx\ndump_modify d format \"%d %.16g\"\nrun 0\n"
        wd, _ = H.run(s)
        fx = dump_fx(os.path.join(wd, "forces.txt"))
        self.assertEqual(cg, [-fx[2 * k + 2] for k in range(len(deltas))])
        # and the cohesion is there: at the smallest overlap it takes about a quarter off the repulsion
        el = 4.0 / 3.0 * YM / (2 * (1 - NU * NU)) * math.sqrt(r / 2 * deltas[0]) * deltas[0]
        self.assertGreater((-cg[0]) / el, 0.6)
        self.assertLess((-cg[0]) / el, 0.9)

    def test_wall(self):
        # a grain of factor 2 pressed on a cohesive wall: k_l pi (R^2 - h^2) - F_elastic, its own factor
        for law in ("l2", "l3"):
            with self.subTest(law=law):
                l, r = 2.0, DP
                d = 0.01 * r
                s = header(law, "hooke/cg") + (
                    "fix wall all wall/gran model hooke/cg tangential history/cg cohesion sjkr/cg primitive type 2 "
                    "xplane 0.0 scaling %s\n"
                    "create_atoms 1 single %r 0 0 units box\nset atom 1 diameter %r density %g\n"
                    "dump d all custom 1 forces.txt id fx\ndump_modify d format \"%%d %%.16g\"\nrun 0\n") % (law, r - d, 2 * r, RHO)
                wd, _ = H.run(s)
                fx = dump_fx(os.path.join(wd, "forces.txt"))[1]
                want = law_stiffness(law, l)[0] * KN * d - k_coh(law, l, l) * math.pi * (r * r - (r - d) ** 2)
                self.assertAlmostEqual(fx, want, delta=1e-9 * abs(want))

    def test_bad_density(self):
        s = "".join("fix  m5 all property/global cohesionEnergyDensity peratomtypepair 2 -1 0 0 0\n"
                    if "cohesionEnergyDensity" in x else x for x in header("l2", "hooke/cg").splitlines(True))
        _, out = H.run(s + "create_atoms 1 single 0 0 0 units box\nset atom 1 diameter 0.001 density 2500\nrun 1\n",
                       expect_fail=True)
        self.assertIn("cohesion sjkr/cg", out)
        self.assertIn("cohesionEnergyDensity", out)
        self.assertIn("types 1-1 is -1", out)


class RollingEpsd2(unittest.TestCase):
    def test_rolling_deceleration(self):
        # pure rolling on a plane under gravity with the torque at its limit mu_r R F_n:
        # a = -(5/7) mu_r g whatever the factor, with the spring k_t R^2 of the scaled normal
        # model. Break caught: the limit from an unscaled normal force (a off by l for l2)
        g, mur = 9.81, 0.15
        for model, law, l in (("hooke/cg", "l2", 1.0), ("hooke/cg", "l2", 2.0), ("hertz/cg", "l3", 2.0),
                              ("hertz/cg", "l2", 4.0)):
            with self.subTest(model=model, law=law, l=l):
                m, r = mass(l), l * DP / 2
                if model == "hooke/cg":
                    kn = law_stiffness(law, l)[0] * KN
                    tc = math.pi * math.sqrt(m / kn)
                    z = r - m * g / kn
                else:
                    es = law_stiffness(law, l)[1] * YM / (2 * (1 - NU * NU))
                    d0 = (m * g / (4.0 / 3.0 * es * math.sqrt(r))) ** (2.0 / 3.0)
                    tc = math.pi * math.sqrt(m / (2 * es * math.sqrt(r * d0)))  # at the resting overlap
                    z = r - d0
                dt = tc / 50.0
                v0 = 0.05
                t_end = 0.5 * v0 / (5.0 / 7.0 * mur * g)
                a = H.rolling_deceleration(header(law, model, dt=dt, rolling="rolling_friction epsd2", cohesion="",
                                                  mur=mur),
                                           "model %s tangential history/cg rolling_friction epsd2" % model, law, g,
                                           z, 2 * r, RHO, v0, dt, t_end)
                self.assertAlmostEqual(a / (-5.0 / 7.0 * mur * g), 1.0, delta=0.02)


if __name__ == "__main__":
    unittest.main(verbosity=2)
