"""Contact model hertz/cg: measured collision time, peak overlap and restitution of head-on
impacts against Hertz's closed forms and an independent integration of LIGGGHTS' damped Hertz
contact, per scaling law, for same-factor, mixed-factor and wall contacts; hertz/cg with
scaling off against stock model hertz; the time-step report; bad input."""
import math
import os
import unittest

import mcg_harness as H

DP = 0.001      # primary diameter [m]
RHO = 2500.0
YM, NU, E, MU = 1.0e7, 0.3, 0.9, 0.5
LAWS = ["l2", "l3", "sds", "sds-fric"]
# Hertz contact duration: 2 delta_max / v * int_0^1 dx / sqrt(1 - x^(5/2))
HERTZ_I = 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)


def mass(l):
    return RHO * math.pi / 6.0 * (l * DP) ** 3


def estar(law, la, lb):
    """E* of a contact of factors la, lb: the law scales the modulus (l3/sds: l^2.5), a mixed
    pair takes the mean of the two same-factor moduli; nu is not scaled"""
    def f(l):
        return l ** 2.5 if law in ("l3", "sds", "sds-fric") else 1.0
    return 0.5 * (f(la) + f(lb)) * YM / (2.0 * (1.0 - NU * NU))


def restitution(law, la, lb, e=E):
    def el(l):
        return e ** math.sqrt(l ** 3) if law in ("sds", "sds-fric") else e
    return 0.5 * (el(la) + el(lb))


def t_hertz(meff, reff, es, v):
    """2.87 (m*^2 / (R* E*^2 v))^(1/5)"""
    dmax = (15.0 * meff * v * v / (16.0 * es * math.sqrt(reff))) ** 0.4
    return 2.0 * HERTZ_I * dmax / v, dmax


def damped(meff, reff, es, e, v):
    """exit speed / impact speed and contact time of LIGGGHTS' damped Hertz contact,
    F = 4/3 E* sqrt(R*) d^1.5 + 2 sqrt(5/6) zeta(e) sqrt(2 E* sqrt(R* d) m*) d', integrated
    (RK4) independently of the plugin"""
    le = math.log(e)
    damp = 2.0 * math.sqrt(5.0 / 6.0) * (-le / math.sqrt(le * le + math.pi ** 2))

    def acc(d, u):
        dd = max(d, 0.0)
        return -(4.0 / 3.0 * es * math.sqrt(reff) * dd ** 1.5 + damp * math.sqrt(2.0 * es * math.sqrt(reff * dd) * meff) * u) / meff
    tc = t_hertz(meff, reff, es, v)[0]
    h = tc / 20000.0
    d, u, t = 0.0, v, 0.0
    while True:
        k1d, k1u = u, acc(d, u)
        k2d, k2u = u + 0.5 * h * k1u, acc(d + 0.5 * h * k1d, u + 0.5 * h * k1u)
        k3d, k3u = u + 0.5 * h * k2u, acc(d + 0.5 * h * k2d, u + 0.5 * h * k2u)
        k4d, k4u = u + h * k3u, acc(d + h * k3d, u + h * k3u)
        dn = d + h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d)
        un = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u)
        if dn < 0.0:
            frac = d / (d - dn)
            return -(u + frac * (un - u)) / v, t + frac * h
        d, u, t = dn, un, t + h


HEADER = """atom_style    granular
atom_modify   map array
boundary      f f f
newton        off
communicate   single vel yes
units         si
region        domain block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box    2 domain
neighbor      {skin} bin
neigh_modify  delay 0
fix  m1 all property/global youngsModulus peratomtype {ym} {ym}
fix  m2 all property/global poissonsRatio peratomtype {nu} {nu}
fix  m3 all property/global coefficientRestitution peratomtypepair 2 {e} {e} {e} {e}
fix  m4 all property/global coefficientFriction peratomtypepair 2 {mu} {mu} {mu} {mu}
{cg}
pair_style  gran model {model} tangential {tangential} {settings}
pair_coeff  * *
timestep    {dt}
"""


def header(law, dt, e=E, nu=NU, stock=False, settings=""):
    return HEADER.format(ym=YM, nu=nu, e=e, mu=MU, skin=0.5 * DP, dt=dt,
                         cg="" if stock else "fix  cg all mcg/factor dp %g" % DP,
                         model="hertz" if stock else "hertz/cg", tangential="history" if stock else "history/cg",
                         settings="" if stock else ("scaling %s %s" % (law, settings)))


def two_body(law, l1, l2, v=0.5, e=E, vt=0.0, stock=False, steps_per_tc=500.0):
    m1, m2 = mass(l1), mass(l2)
    meff = m1 * m2 / (m1 + m2)
    r1, r2 = l1 * DP / 2, l2 * DP / 2
    reff = r1 * r2 / (r1 + r2)
    es = estar(law, l1, l2)
    tc, dmax = t_hertz(meff, reff, es, v)
    dt = tc / steps_per_tc
    gap = 0.2 * v * tc
    script = header(law, dt, e=e, stock=stock) + """
create_atoms 1 single {x1} 0 0 units box
create_atoms 1 single {x2} 0 0 units box
set atom 1 diameter {d1} density {rho}
set atom 2 diameter {d2} density {rho}
velocity all set 0 0 0 units box
set atom 1 vx {v1} vy {w1}
set atom 2 vx {v2} vy {w2}
fix integr all nve/sphere
variable dist equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)
variable u1 equal vx[1]
variable u2 equal vx[2]
variable t2 equal vy[2]
variable o2 equal omegaz[2]
variable tt equal time
fix out all print 1 "${{tt}} ${{dist}} ${{u1}} ${{u2}} ${{t2}} ${{o2}}" file coll.txt screen no
run {n}
""".format(x1=-(r1 + gap / 2), x2=r2 + gap / 2, d1=2 * r1, d2=2 * r2, rho=RHO,
           v1=v * m2 / (m1 + m2), v2=-v * m1 / (m1 + m2), w1=vt * m2 / (m1 + m2), w2=-vt * m1 / (m1 + m2),
           n=int(3.0 * tc / dt))
    wd, out = H.run(script)
    rows = H.read_table(os.path.join(wd, "coll.txt"))
    t = [r[0] for r in rows]
    ov = [r1 + r2 - r[1] for r in rows]
    cr = H.crossings(t, ov)
    return dict(tc=cr[1] - cr[0] if len(cr) >= 2 else float("nan"), ncross=len(cr), dmax=max(ov),
                e=-(rows[-1][3] - rows[-1][2]) / (rows[0][3] - rows[0][2]),
                tc_pred=tc, dmax_pred=dmax, meff=meff, reff=reff, es=es, rows=rows, out=out)


class HeadOn(unittest.TestCase):
    def test_elastic_same_and_mixed_factors(self):
        # elastic (e = 1): the contact's duration and peak overlap are Hertz's closed forms
        # with the law's modulus and the pair's own R*, m*. Breaks caught: the modulus not
        # scaled by l^2.5 under l3/sds (t_c off by l), R* from regular radii of one side only,
        # kn = 2 E* sqrt(R* d) (Hertz's S_n) used as the force's stiffness (t_c off 19 %)
        for law in LAWS:
            for l1, l2 in ((1.0, 1.0), (2.0, 2.0), (1.0, 4.0)):
                with self.subTest(law=law, l1=l1, l2=l2):
                    r = two_body(law, l1, l2, e=1.0)
                    self.assertEqual(r["ncross"], 2)
                    self.assertAlmostEqual(r["tc"], r["tc_pred"], delta=0.003 * r["tc_pred"])
                    self.assertAlmostEqual(r["dmax"], r["dmax_pred"], delta=0.003 * r["dmax_pred"])
                    self.assertAlmostEqual(r["e"], 1.0, delta=1e-3)

    def test_laws_scale_as_stated(self):
        # l2 keeps the relative overlap (t_c ~ l), l3 keeps the primary pair's collision
        # time and absolute overlap: measured ratios, factor 2 against factor 1
        p = {law: (two_body(law, 1.0, 1.0, e=1.0), two_body(law, 2.0, 2.0, e=1.0)) for law in ("l2", "l3")}
        self.assertAlmostEqual(p["l2"][1]["tc"] / p["l2"][0]["tc"], 2.0, delta=0.006)
        self.assertAlmostEqual(p["l2"][1]["dmax"] / p["l2"][0]["dmax"], 2.0, delta=0.006)
        self.assertAlmostEqual(p["l3"][1]["tc"] / p["l3"][0]["tc"], 1.0, delta=0.003)
        self.assertAlmostEqual(p["l3"][1]["dmax"] / p["l3"][0]["dmax"], 1.0, delta=0.003)

    def test_damped_restitution(self):
        # damped: restitution and duration of an independent integration of LIGGGHTS' damped
        # Hertz contact, with the law's restitution (sds: e^sqrt(l^3); mixed: the mean), at
        # two impact speeds (Hertz's damping keeps restitution independent of speed). Breaks
        # caught: the damping from the regular masses instead of the pair's m*, sds not
        # applied to the restitution, the damping without sqrt(5/6)
        for law in ("l3", "sds"):
            for l1, l2 in ((1.0, 1.0), (2.0, 2.0), (1.0, 4.0)):
                for v in (0.5, 2.0):
                    with self.subTest(law=law, l1=l1, l2=l2, v=v):
                        r = two_body(law, l1, l2, v=v)
                        e_pred, tc_pred = damped(r["meff"], r["reff"], r["es"], restitution(law, l1, l2), v)
                        self.assertAlmostEqual(r["e"], e_pred, delta=0.003 * e_pred)
                        self.assertAlmostEqual(r["tc"], tc_pred, delta=0.004 * tc_pred)

    def test_mixed_pair_uses_its_own_geometry(self):
        # the pair's Hertz effective radius decides, not a mean of the two same-factor pairs'
        # radii: the latter would lengthen the 1-4 contact by 9 %, far outside the tolerance
        r = two_body("l3", 1.0, 4.0, e=1.0)
        r_mean = 0.5 * (0.25e-3 + 1.0e-3)
        t_alt = t_hertz(r["meff"], r_mean, r["es"], 0.5)[0]
        self.assertAlmostEqual(r["tc"], r["tc_pred"], delta=0.003 * r["tc_pred"])
        self.assertGreater(abs(r["tc"] - t_alt) / t_alt, 0.05)


class Stock(unittest.TestCase):
    def test_scaling_off_is_stock_hertz(self):
        # hertz/cg with scaling off and every factor 1 reproduces LIGGGHTS' model hertz with
        # tangential history on an oblique impact (normal, tangential and spin) to round-off
        cg = two_body("off", 1.0, 1.0, vt=0.4)
        stock = two_body("off", 1.0, 1.0, vt=0.4, stock=True)
        self.assertEqual(len(cg["rows"]), len(stock["rows"]))
        worst = 0.0
        for a, b in zip(cg["rows"], stock["rows"]):
            for x, y in zip(a[1:], b[1:]):
                worst = max(worst, abs(x - y) / max(abs(y), 1e-3))
        self.assertLess(worst, 1e-10)
        self.assertGreater(max(abs(q[5]) for q in stock["rows"]), 10.0)  # friction acted: it spun


def wall_impact(law, l, v=0.5, e=1.0):
    """an entity of factor l hits the primitive wall x = 0 head-on"""
    m, r = mass(l), l * DP / 2
    es = estar(law, l, l)  # wall type 2 has the grains' material: E* is the same-factor one
    tc, dmax = t_hertz(m, r, es, v)
    dt = tc / 500.0
    gap = 0.2 * v * tc
    script = header(law, dt, e=e) + """
fix wall all wall/gran model hertz/cg tangential history/cg primitive type 2 xplane 0.0 scaling {law}
create_atoms 1 single {x} 0 0 units box
set atom 1 diameter {d} density {rho}
velocity all set {vx} 0 0 units box
fix integr all nve/sphere
variable px equal x[1]
variable u equal vx[1]
variable tt equal time
fix out all print 1 "${{tt}} ${{px}} ${{u}}" file wall.txt screen no
run {n}
""".format(law=law, x=r + gap, d=2 * r, rho=RHO, vx=-v, n=int(3.0 * tc / dt))
    wd, out = H.run(script)
    rows = H.read_table(os.path.join(wd, "wall.txt"))
    t = [q[0] for q in rows]
    ov = [r - q[1] for q in rows]
    cr = H.crossings(t, ov)
    return dict(tc=cr[1] - cr[0], tc_pred=tc, dmax=max(ov), dmax_pred=dmax, e=-rows[-1][2] / rows[0][2], out=out)


class Wall(unittest.TestCase):
    def test_wall_uses_own_factor(self):
        # the wall contact: R* = r, m* = m, the entity's own factor. Breaks caught: the wall
        # table's level taken from the wall (factor 1), R* = r / 2 as for a particle pair
        for law in ("l2", "l3"):
            for l in (1.0, 2.0, 4.0):
                with self.subTest(law=law, l=l):
                    r = wall_impact(law, l)
                    self.assertAlmostEqual(r["tc"], r["tc_pred"], delta=0.003 * r["tc_pred"])
                    self.assertAlmostEqual(r["dmax"], r["dmax_pred"], delta=0.003 * r["dmax_pred"])


class TimeStep(unittest.TestCase):
    def collision_time_line(self, out):
        for line in out.splitlines():
            if line.startswith("model hertz/cg: scaling") and "shortest collision time" in line:
                return line
        raise AssertionError("no collision-time line in the output")

    def test_report_and_warning(self):
        # the reported shortest collision time is Hertz's at check_velocity for the
        # shortest pair present (factor 1 and 4 under l2: the 1-1 pair, R* = r / 2);
        # a time step above timestep_fraction of it warns
        tc11 = t_hertz(mass(1.0) / 2, DP / 4, estar("l2", 1, 1), 2.0)[0]
        for dt, warns in ((0.05 * tc11, False), (0.2 * tc11, True)):
            with self.subTest(dt=dt):
                s = HEADER.format(ym=YM, nu=NU, e=E, mu=MU, skin=0.5 * DP, dt=dt, cg="fix  cg all mcg/factor dp %g" % DP,
                                  model="hertz/cg", tangential="history/cg", settings="scaling l2 check_velocity 2.0")
                s += ("create_atoms 1 single 0 0 0 units box\nset atom 1 diameter 0.001 density 2500\n"
                      "create_atoms 1 single 0.01 0 0 units box\nset atom 2 diameter 0.004 density 2500\n"
                      "fix integr all nve/sphere\nrun 1\n")
                _, out = H.run(s)
                line = self.collision_time_line(out)
                t = float(line.split("shortest collision time")[1].split()[0])
                self.assertAlmostEqual(t, tc11, delta=2e-4 * tc11)
                self.assertIn("at 2 m/s", line)
                self.assertIn("factors 1 / 1", line)
                self.assertEqual("exceeds 0.1 of the shortest collision time" in out, warns)


def hertz_scene(script, v_check):
    """a scene of mcg_scenes.base() with the linear material and model swapped for Hertz's"""
    out = []
    for line in script.splitlines(True):
        if "property/global kn " in line:
            line = "fix  m1 all property/global youngsModulus peratomtype %g %g\n" % (YM, YM)
        elif "property/global kt " in line:
            line = "fix  m2 all property/global poissonsRatio peratomtype %g %g\n" % (NU, NU)
        line = line.replace("model hooke/cg", "model hertz/cg")
        if line.startswith("pair_style"):
            line = line.rstrip("\n") + " check_velocity %g\n" % v_check
        out.append(line)
    return "".join(out)


class Growth(unittest.TestCase):
    RATE, THR, GAP, VCHECK = 0.001, 0.1, 1.9 * DP, 0.7

    def test_relax_rate_from_the_hertz_collision_time(self):
        # the relax rule grows a grower in contact at f x d_regular per collision time: under
        # hertz/cg the Hertz collision time of its own pair at check_velocity (the scene of
        # test_growth.GrowthRate: a factor-2 grain refined between a floor and a lid).
        # Break caught: the relaxation timed by a linear stiffness the Hertz table does not
        # hold (a zero kn: no relaxation at all), check_velocity ignored
        from mcg_scenes import REFINE_ALL, base, single, state
        s = base(lx=0.02, ly=0.02, lz=self.GAP, boundary="f f f", growth=self.THR, gravity=False, lid=True,
                 rule="relax", rate=self.RATE)
        s = hertz_scene(s, self.VCHECK) + single(1, 0.01, 0.01, 0.5 * self.GAP, 2 * DP)
        s += "unfix integr\n" + REFINE_ALL
        wd, out = H.run(s)
        a = state(out, "after")
        self.assertEqual(a["n"], 8)
        self.assertEqual(a["shrunk"], 0, "children did not reach their regular size")
        tr = H.read_table(os.path.join(wd, "track.txt"))
        pts = [(r[0], r[6]) for r in tr if 0.46 * DP <= r[6] <= 0.49 * DP]
        self.assertGreater(len(pts), 100)
        (s0, r0), (s1, r1) = pts[0], pts[-1]
        slope = (r1 - r0) / ((s1 - s0) * 3e-6)
        tc = t_hertz(mass(1.0) / 2, DP / 4, estar("l2", 1, 1), self.VCHECK)[0]
        self.assertAlmostEqual(slope / (self.RATE * DP / tc), 1.0, delta=0.03)


class BadInput(unittest.TestCase):
    def fails(self, script, *phrases):
        _, out = H.run(script + "create_atoms 1 single 0 0 0 units box\nrun 1\n", expect_fail=True)
        for p in phrases:
            self.assertIn(p, out)

    def test_bad_values(self):
        self.fails(header("l2", 1e-7, nu=0.5), "model hertz/cg", "poissonsRatio", "type 1 is 0.5", "(-1, 0.5)")
        self.fails(header("l2", 1e-7, settings="check_velocity 0"), "model hertz/cg", "check_velocity must be > 0", "got 0")
        self.fails(header("l2", 1e-7, settings="timestep_fraction 2"), "model hertz/cg", "timestep_fraction", "got 2")
        self.fails(header("l2", 1e-7, e=0.0), "model hertz/cg", "coefficientRestitution", "(0, 1]")
        no_modulus = "".join(x for x in header("l2", 1e-7).splitlines(True) if "youngsModulus" not in x)
        self.fails(no_modulus, "youngsModulus")


if __name__ == "__main__":
    unittest.main()
