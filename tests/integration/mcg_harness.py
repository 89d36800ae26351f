"""Run the project's LIGGGHTS build on generated input scripts and read back numbers.

Stdlib only, so that the tests run with the system python3 (scripts/ on PYTHONPATH, as CTest
sets it). The binary is taken from $LIGGGHTS_BIN (CTest sets it) or build/liggghts; running it
and reading its tables is mcgtools' (liggghts.run, tables.read_table), re-exported here.
"""
import math

from mcgtools import stl
from mcgtools.liggghts import RunError, binary, run  # noqa: F401
from mcgtools.revision import ROOT  # noqa: F401  (the checkout's root)
from mcgtools.tables import read_table  # noqa: F401


def marked(output, key):
    """values printed by the input as 'MCG key v1 v2 ...' (last occurrence)"""
    val = None
    for line in output.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0] == "MCG" and parts[1] == key:
            val = [float(x) for x in parts[2:]]
    if val is None:
        raise KeyError("no 'MCG %s' line in the output" % key)
    return val


def crossings(t, y):
    """times where y changes sign (linear interpolation)"""
    out = []
    for k in range(1, len(y)):
        if (y[k - 1] <= 0.0 < y[k]) or (y[k - 1] > 0.0 >= y[k]):
            out.append(t[k - 1] + (t[k] - t[k - 1]) * (0.0 - y[k - 1]) / (y[k] - y[k - 1]))
    return out


def stl_square(axis_value, half):
    """ASCII STL of the square |y|, |z| <= half in the plane x = axis_value (two triangles)"""
    return stl.stl_text(stl.square_x(axis_value, half), "square")


# --- the linear spring-dashpot predictions, written out independently of the plugin ---

def zeta(e):
    le = math.log(e)
    return -le / math.sqrt(math.pi ** 2 + le ** 2)


def t_collision(kn, meff, e):
    return math.pi / (math.sqrt(kn / meff) * math.sqrt(1.0 - zeta(e) ** 2))


def delta_max(kn, meff, e, v):
    w0 = math.sqrt(kn / meff)
    z = zeta(e)
    wd = w0 * math.sqrt(1.0 - z * z)
    tp = math.atan2(math.sqrt(1.0 - z * z), z) / wd
    return v / wd * math.exp(-z * w0 * tp) * math.sin(wd * tp)


def scaled(law, l, kn, kt, e, mu):
    """same-factor parameter set (kn, kt, e, mu) of the paper's laws"""
    n = l ** 3
    if law == "l2":
        return l * kn, l * kt, e, mu
    if law == "l3":
        return n * kn, n * kt, e, mu
    if law in ("sds", "sds-fric"):
        return n * kn, n * kt, e ** math.sqrt(n), (mu / math.sqrt(l) if law == "sds-fric" else mu)
    if law == "off":
        return kn, kt, e, mu
    raise ValueError(law)


def slope(t, y):
    """least-squares slope of y(t)"""
    k = len(t)
    tm, ym = sum(t) / k, sum(y) / k
    return sum((ti - tm) * (yi - ym) for ti, yi in zip(t, y)) / sum((ti - tm) ** 2 for ti in t)


def rolling_deceleration(head, wall_model, law, g, z, d, rho, v0, dt, t_end):
    """a sphere of diameter d resting at height z on the wall z = 0 (model wall_model, scaling
    law) under gravity g, set rolling at v0: the slope of its velocity over t_end (head: the
    input up to the pair style and time step)"""
    import os
    script = head + """
fix wall all wall/gran {m} primitive type 2 zplane 0.0 scaling {law}
fix grav all gravity {g} vector 0 0 -1
create_atoms 1 single -0.04 0 {z} units box
set atom 1 diameter {d} density {rho}
velocity all set 0 0 0 units box
fix integr all nve/sphere
run {nsettle}
set atom 1 vx {v0} omegay {w0}
variable u equal vx[1]
variable tt equal time
fix out all print 10 "${{tt}} ${{u}}" file roll.txt screen no
run {n}
""".format(m=wall_model, law=law, g=g, z=z, d=d, rho=rho, v0=v0, w0=2 * v0 / d, nsettle=int(0.01 / dt),
           n=int(t_end / dt))
    wd, _ = run(script)
    rows = read_table(os.path.join(wd, "roll.txt"))
    return slope([q[0] for q in rows], [q[1] for q in rows])
