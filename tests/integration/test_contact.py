"""Contact model hooke/cg: measured restitution, collision time, peak overlap, friction and
rolling resistance against the linear spring-dashpot predictions, for each scaling law."""
import math
import os
import unittest

import mcg_harness as H

DP = 0.001      # primary diameter [m]
RHO = 2500.0
KN, KT, E, MU = 1000.0, 1000.0, 0.9, 0.5
FACTORS = [1.0, 2.0 ** (1.0 / 3.0), 2.0, 4.0]
LAWS = ["l2", "l3", "sds", "sds-fric"]


def mass(l):
    return RHO * math.pi / 6.0 * (l * DP) ** 3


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
fix  m1 all property/global kn peratomtypepair 2 {kn} {kn} {kn} {kn}
fix  m2 all property/global kt peratomtypepair 2 {kt} {kt} {kt} {kt}
fix  m3 all property/global coefficientRestitution peratomtypepair 2 {e} {e} {e} {e}
fix  m4 all property/global coefficientFriction peratomtypepair 2 {mu} {mu} {mu} {mu}
fix  m5 all property/global coefficientRollingFriction peratomtypepair 2 {mur} {mur} {mur} {mur}
fix  cg all mcg/factor dp {dp}
pair_style  gran model hooke/cg tangential history/cg {rolling} scaling {law} {limit} {mixing}
pair_coeff  * *
timestep    {dt}
"""


def header(law, dt, skin, e=E, mu=MU, mur=0.0, rolling=False, limit=False, mixing=None):
    return HEADER.format(kn=KN, kt=KT, e=e, mu=mu, mur=mur, dp=DP, law=law, dt=dt, skin=skin,
                         rolling="rolling_friction cdt" if rolling else "",
                         limit="limitForce on" if limit else "",
                         mixing="mixing %s" % mixing if mixing else "")


def measure(rows, rsum):
    """contact duration, peak overlap, relative normal velocity before/after (x)"""
    t = [r[0] for r in rows]
    ov = [rsum - r[1] for r in rows]
    cr = H.crossings(t, ov)
    return cr, max(ov)


def two_body(law, l1, l2, v=0.5, e=E, nprocs=1, mixing=None, steps_per_tc=500.0, vt=0.0):
    m1, m2 = mass(l1), mass(l2)
    meff = m1 * m2 / (m1 + m2)
    kn, _, e_mix, _ = mixed(law, l1, l2, e)
    if mixing == "params" and l1 != l2:
        e_mix = params_restitution(law, l1, l2, e)
    tc = H.t_collision(kn, meff, e_mix)
    dt = tc / steps_per_tc
    r1, r2 = l1 * DP / 2, l2 * DP / 2
    gap = 0.2 * v * tc
    script = header(law, dt, skin=0.5 * DP, e=e, mixing=mixing) + """
create_atoms 1 single {x1} 0 0 units box
create_atoms 1 single {x2} 0 0 units box
set atom 1 diameter {d1} density {rho}
set atom 2 diameter {d2} density {rho}
velocity all set 0 0 0 units box
set atom 1 vx {v1} vy {w1}
set atom 2 vx {v2} vy {w2}
fix integr all nve/sphere
variable dist equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)
variable dy equal y[2]-y[1]
variable u1 equal vx[1]
variable u2 equal vx[2]
variable t1 equal vy[1]
variable t2 equal vy[2]
variable tt equal time
fix out all print 1 "${{tt}} ${{dist}} ${{u1}} ${{u2}} ${{t1}} ${{t2}} ${{dy}}" file coll.txt screen no
run {n}
""".format(x1=-(r1 + gap / 2), x2=r2 + gap / 2, d1=2 * r1, d2=2 * r2, rho=RHO,
           v1=v * m2 / (m1 + m2), v2=-v * m1 / (m1 + m2), w1=vt * m2 / (m1 + m2), w2=-vt * m1 / (m1 + m2),
           n=int(3.0 * tc / dt))
    wd, out = H.run(script, nprocs=nprocs)
    rows = H.read_table(os.path.join(wd, "coll.txt"))
    cr, dmax = measure(rows, r1 + r2)

    def vnormal(r):  # relative velocity along the line of centres (x, y plane)
        dx = r[1] ** 2 - r[6] ** 2
        dx = math.sqrt(max(dx, 0.0))
        return ((r[3] - r[2]) * dx + (r[5] - r[4]) * r[6]) / r[1]
    vrel0, vrel1 = vnormal(rows[0]), vnormal(rows[-1])
    # tangential impulse on body 2 against the normal one (Coulomb: at most mu)
    jt = abs(m2 * (rows[-1][5] - rows[0][5]))
    jn = abs(m2 * (rows[-1][3] - rows[0][3]))
    return dict(tc=cr[1] - cr[0] if len(cr) >= 2 else float("nan"), e=-vrel1 / vrel0, dmax=dmax, jt=jt, jn=jn,
                mu_mix=mixed(law, l1, l2, e)[3],
                tc_pred=tc, e_pred=e_mix, dmax_pred=H.delta_max(kn, meff, e_mix, v), ncross=len(cr),
                out=out)


def params_zeta(law, l1, l2, e=E):
    """damping ratio of a mixed contact whose damping is the mean of the two same-factor ones
    (pairs of regular masses), written out independently of the plugin"""
    def gamma(l):
        kn, _, el, _ = H.scaled(law, l, KN, KT, e, MU)
        return 2 * H.zeta(el) * math.sqrt(0.5 * mass(l) * kn)
    m1, m2 = mass(l1), mass(l2)
    meff = m1 * m2 / (m1 + m2)
    kn = mixed(law, l1, l2, e)[0]
    return 0.5 * (gamma(l1) + gamma(l2)) / (2 * math.sqrt(meff * kn))


def params_restitution(law, l1, l2, e=E):
    z = params_zeta(law, l1, l2, e)
    return math.exp(-math.pi * z / math.sqrt(1 - z * z))


def mixed(law, l1, l2, e=E):
    a = H.scaled(law, l1, KN, KT, e, MU)
    b = H.scaled(law, l2, KN, KT, e, MU)
    if l1 == l2:
        return a
    return tuple(0.5 * (x + y) for x, y in zip(a, b))


class HeadOn(unittest.TestCase):
    def test_same_factor_all_laws(self):
        m0 = mass(1.0) / 2
        tp = H.t_collision(KN, m0, E)
        for law in LAWS:
            for l in FACTORS:
                with self.subTest(law=law, l=l):
                    r = two_body(law, l, l)
                    self.assertEqual(r["ncross"], 2)
                    # restitution: e_p for l2/l3, e_p^sqrt(l^3) for sds
                    e_exp = E ** math.sqrt(l ** 3) if law.startswith("sds") else E
                    self.assertAlmostEqual(r["e"], e_exp, delta=0.005 * e_exp)
                    # collision time: l t_p for l2; t_p (with the damping of e_g) otherwise
                    if law == "l2":
                        self.assertAlmostEqual(r["tc"] / tp, l, delta=0.005 * l)
                    elif law == "l3":
                        self.assertAlmostEqual(r["tc"] / tp, 1.0, delta=0.005)
                    self.assertAlmostEqual(r["tc"], r["tc_pred"], delta=0.005 * r["tc_pred"])
                    # peak overlap: l3 equal absolute, l2 equal relative to the primary case
                    d1 = H.delta_max(KN, m0, E, 0.5)
                    if law == "l3":
                        self.assertAlmostEqual(r["dmax"] / d1, 1.0, delta=0.01)
                    if law == "l2":
                        self.assertAlmostEqual(r["dmax"] / (l * d1), 1.0, delta=0.01)
                    self.assertAlmostEqual(r["dmax"], r["dmax_pred"], delta=0.01 * r["dmax_pred"])

    def test_mixed_factor_uses_mean_parameters(self):
        for law in LAWS:
            for l1, l2 in [(1.0, 2.0), (2.0 ** (1.0 / 3.0), 4.0)]:
                with self.subTest(law=law, l1=l1, l2=l2):
                    r = two_body(law, l1, l2)
                    self.assertAlmostEqual(r["e"], r["e_pred"], delta=0.005 * r["e_pred"])
                    self.assertAlmostEqual(r["tc"], r["tc_pred"], delta=0.005 * r["tc_pred"])
                    self.assertAlmostEqual(r["dmax"], r["dmax_pred"], delta=0.01 * r["dmax_pred"])

    def test_mixed_factor_params_mixing_and_coarse_step(self):
        # the paper's mixing (mean of the dampings) and the restitution mixing, every law, at
        # dt = t_c / 50 of that pair: restitution and collision time against the analytical ones
        for mixing in ("params", "restitution"):
            for law in LAWS:
                for l1, l2 in [(1.0, 2.0), (1.0, 4.0)]:
                    if mixing == "params" and params_zeta(law, l1, l2) >= 1.0:
                        # the mean of the dampings overdamps this pair (SDS 1 / 4): no bounce
                        continue
                    with self.subTest(mixing=mixing, law=law, l1=l1, l2=l2):
                        r = two_body(law, l1, l2, mixing=mixing, steps_per_tc=50.0)
                        self.assertEqual(r["ncross"], 2)
                        self.assertAlmostEqual(r["e"], r["e_pred"], delta=0.02 * r["e_pred"])
                        self.assertAlmostEqual(r["tc"], r["tc_pred"], delta=0.03 * r["tc_pred"])
        # the two rules differ where the masses differ: more damping with params under l2
        self.assertLess(params_restitution("l2", 1.0, 4.0), 0.95 * E)

    def test_oblique_mixed_factors(self):
        # an oblique impact at mixed factors, every law: the normal restitution and duration
        # are the head-on ones, and the tangential impulse obeys Coulomb (at most mu_mix J_n)
        for law in LAWS:
            for l1, l2 in [(1.0, 2.0), (2.0 ** (1.0 / 3.0), 4.0)]:
                with self.subTest(law=law, l1=l1, l2=l2):
                    r = two_body(law, l1, l2, vt=0.25, steps_per_tc=50.0)
                    self.assertAlmostEqual(r["e"], r["e_pred"], delta=0.02 * r["e_pred"])
                    self.assertAlmostEqual(r["tc"], r["tc_pred"], delta=0.03 * r["tc_pred"])
                    self.assertGreater(r["jt"], 0.0)
                    self.assertLessEqual(r["jt"], r["mu_mix"] * r["jn"] * (1 + 1e-6))

    def test_scaling_off_is_plain_linear_spring_dashpot(self):
        r = two_body("off", 1.0, 1.0)
        self.assertAlmostEqual(r["e"], E, delta=0.005)
        self.assertAlmostEqual(r["tc"], H.t_collision(KN, mass(1.0) / 2, E), delta=0.005 * r["tc"])


def wall_impact(law, l, kind, v=0.5, theta_deg=0.0, e=E, mu=MU, limit=False):
    """entity of factor l hits the wall x = 0 (primitive plane or STL mesh) at angle theta
    from the normal; returns measured normal restitution, contact time, tangential ratio"""
    m = mass(l)
    kn, _, e_l, _ = H.scaled(law, l, KN, KT, e, mu)
    tc = H.t_collision(kn, m, e_l)
    dt = tc / 500.0
    r = l * DP / 2
    vn = v * math.cos(math.radians(theta_deg))
    vt = v * math.sin(math.radians(theta_deg))
    gap = 0.2 * vn * tc
    wall_model = "model hooke/cg tangential history/cg"
    settings = "scaling {law} {limit}".format(law=law, limit="limitForce on" if limit else "")
    if kind == "plane":
        wall = "fix wall all wall/gran {m} primitive type 2 xplane 0.0 {s}\n".format(m=wall_model, s=settings)
        files = {}
    else:
        wall = ("fix mesh all mesh/surface file wall.stl type 2\n"
                "fix wall all wall/gran {m} mesh n_meshes 1 meshes mesh {s}\n").format(m=wall_model, s=settings)
        files = {"wall.stl": H.stl_square(0.0, 0.04)}
    script = header(law, dt, skin=0.5 * DP, e=e, mu=mu, limit=limit) + wall + """
create_atoms 1 single {x} 0 0 units box
set atom 1 diameter {d} density {rho}
velocity all set {vx} 0 {vz} units box
fix integr all nve/sphere
variable px equal x[1]
variable u equal vx[1]
variable w equal vz[1]
variable tt equal time
fix out all print 1 "${{tt}} ${{px}} ${{u}} ${{w}}" file wall.txt screen no
run {n}
""".format(x=r + gap, d=2 * r, rho=RHO, vx=-vn, vz=vt, n=int(3.0 * tc / dt))
    wd, out = H.run(script, files=files)
    rows = H.read_table(os.path.join(wd, "wall.txt"))
    t = [q[0] for q in rows]
    ov = [r - q[1] for q in rows]
    cr = H.crossings(t, ov)
    return dict(e=-rows[-1][2] / rows[0][2], tc=cr[1] - cr[0] if len(cr) >= 2 else float("nan"),
                et=rows[-1][3] / rows[0][3] if vt else None, e_pred=e_l, tc_pred=tc,
                dmax=max(ov), dmax_pred=H.delta_max(kn, m, e_l, vn))


class Wall(unittest.TestCase):
    def test_wall_uses_own_factor(self):
        for kind in ("plane", "mesh"):
            for law in LAWS:
                for l in (1.0, 2.0, 4.0):
                    with self.subTest(kind=kind, law=law, l=l):
                        r = wall_impact(law, l, kind)
                        self.assertAlmostEqual(r["e"], r["e_pred"], delta=0.005 * r["e_pred"])
                        self.assertAlmostEqual(r["tc"], r["tc_pred"], delta=0.005 * r["tc_pred"])
                        self.assertAlmostEqual(r["dmax"], r["dmax_pred"], delta=0.01 * r["dmax_pred"])

    def test_oblique_sliding_impact(self):
        # rigid-body sliding impact: vt'/vt = 1 - mu (1 + e) cot(theta), with mu/sqrt(l) for sds-fric
        mu, theta = 0.1, 70.0
        for law, l in [("l3", 1.0), ("l3", 2.0), ("sds-fric", 2.0), ("sds-fric", 4.0), ("l2", 2.0)]:
            for kind in ("plane", "mesh"):
                with self.subTest(law=law, l=l, kind=kind):
                    r = wall_impact(law, l, kind, theta_deg=theta, mu=mu, limit=True)
                    mu_l = mu / math.sqrt(l) if law == "sds-fric" else mu
                    et_pred = 1.0 - mu_l * (1.0 + r["e"]) / math.tan(math.radians(theta))
                    # the rigid-body value ignores the short stick phase at first touch, in which
                    # the tangential dashpot acts; it grows with the damping (e_g = 0.43 at l = 4
                    # under sds): 0.003 of slack, 0.005 there. A missing mu/sqrt(l) is off by 0.03.
                    tol = 0.005 if r["e"] < 0.6 else 0.003
                    self.assertAlmostEqual(r["et"], et_pred, delta=tol)


class Rolling(unittest.TestCase):
    def test_rolling_resistance_deceleration(self):
        # pure rolling on a plane under gravity: a = -(5/7) mu_r g (solid sphere, CDT torque)
        g, mur = 9.81, 0.15
        for law, l in [("l2", 1.0), ("l2", 2.0), ("sds", 2.0)]:
            with self.subTest(law=law, l=l):
                m = mass(l)
                kn = H.scaled(law, l, KN, KT, E, MU)[0]
                dt = H.t_collision(kn, m, E) / 50.0
                r = l * DP / 2
                v0 = 0.05
                t_end = 0.5 * v0 / (5.0 / 7.0 * mur * g)
                a = H.rolling_deceleration(header(law, dt, skin=0.5 * DP, mur=mur, rolling=True),
                                           "model hooke/cg tangential history/cg rolling_friction cdt", law, g,
                                           r - m * g / kn, 2 * r, RHO, v0, dt, t_end)
                self.assertAlmostEqual(a / (-5.0 / 7.0 * mur * g), 1.0, delta=0.02)


if __name__ == "__main__":
    unittest.main(verbosity=2)
