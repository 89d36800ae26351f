"""A fixed-seed trajectory held to round-off against the committed one.

The scene: 27 grains of factor 2 and 27 of factor 1 in a small periodic box with a frictional
floor and gravity, each set moving by a fixed rule (no random numbers), so that same-factor,
mixed-factor and wall contacts, friction and rolling resistance act from the first steps. At
step 3000, with the grains in a heap on the floor, a refinement zone over the lower half of the
box refines the factor-2 grains there (each into 8 shrunk children, which then grow against
their neighbours). At step 6000 the state of every entity is written: tag, factor, radius,
position, velocity, spin.

The test compares it with `regression_trajectory.csv` (written by this file with --write, on
purpose, when a change is meant to move the trajectory; say why in the commit): the entity
set must be the same, and positions, velocities and spins must agree to round-off (1e-9 of
their scale, far below any change of the physics and far above the last-bit differences that
another compiler's ordering of the same sums would give over 6000 steps).

Break caught (checked once): the normal damping of hooke/cg scaled by 1.000001 moves the
positions at step 6000 by 1.2e-5 m (1e-3 of their scale: the heap's contacts amplify a change
about a thousandfold) and fails; round-off (1e-16) amplified alike stays near 1e-13.

    python3 tests/integration/test_regression.py --write   (PYTHONPATH=scripts)
"""
import math
import os
import re
import sys
import unittest

import mcg_harness as H
from mcg_scenes import DP, RHO, base

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "regression_trajectory.csv")
COLUMNS = ["id", "factor", "radius", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"]
L = 0.012


def grains():
    """two interleaved 3 x 3 x 3 lattices: factor 2 (2 mm) and factor 1 (1 mm), each grain with a
    velocity and a spin set by its index (a fixed rule, no random numbers)"""
    s = ""
    i = 0
    for k in range(3):
        for j in range(3):
            for m in range(3):
                for big in (True, False):
                    i += 1
                    d = 2 * DP if big else DP
                    x = 0.002 + 0.004 * m + (0.0 if big else -0.0019)
                    y = 0.002 + 0.004 * j + (0.0 if big else -0.0017)
                    z = 0.0015 + 0.0042 * k + (0.0 if big else 0.0022)
                    vx = 0.05 * math.sin(1.3 * i)
                    vy = 0.05 * math.cos(0.7 * i)
                    vz = -0.3 - 0.05 * (i % 5)
                    s += ("create_atoms 1 single %.15g %.15g %.15g units box\n"
                          "set atom %d diameter %.15g density %g\n"
                          "set atom %d vx %.15g vy %.15g vz %.15g omegax %.15g omegay %.15g omegaz %.15g\n"
                          % (x, y, z, i, d, RHO, i, vx, vy, vz, 20 * math.cos(i), 20 * math.sin(2 * i), 5.0 * (i % 3)))
    return s


def scene():
    s = base(lx=L, ly=L, lz=0.03, growth=0.015, dt=3e-6)
    s = s.replace("fix  m4 all", "fix  m5 all property/global coefficientRollingFriction peratomtypepair 2 "
                  "0.15 0.15 0.15 0.15\nfix  m4 all")
    s = s.replace("tangential history/cg scaling", "tangential history/cg rolling_friction cdt scaling")
    s += grains()
    s += """run 3000
region lower block INF INF INF INF INF 0.008 units box
fix ref all mcg/refine region lower target 1 every 50
run 3000
compute rad all property/atom radius
dump out all custom 1 state.txt id f_cgFactor c_rad x y z vx vy vz omegax omegay omegaz
dump_modify out sort id format "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g"
run 0
"""
    return s


def trajectory():
    wd, out = H.run(scene())
    rows = []
    with open(os.path.join(wd, "state.txt")) as f:
        lines = f.read().splitlines()
    start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
    for line in lines[start:]:
        if line.startswith("ITEM"):
            break
        v = line.split()
        rows.append([int(v[0])] + [float(x) for x in v[1:]])
    return rows, out


def read_reference():
    rows = []
    with open(REFERENCE) as f:
        next(f)
        for line in f:
            v = line.strip().split(",")
            rows.append([int(v[0])] + [float(x) for x in v[1:]])
    return rows


class Trajectory(unittest.TestCase):
    def test_matches_the_committed_trajectory(self):
        now, out = trajectory()
        ref = read_reference()
        nref = int(re.findall(r"(\d+) refinements so far changed", out)[-1])
        self.assertGreaterEqual(nref, 20, "the scene no longer refines most of its factor-2 grains")
        self.assertEqual(len(ref), 54 + 7 * nref, "each refinement makes 8 of 1")
        self.assertEqual([r[0] for r in now], [r[0] for r in ref], "the entity set (tags) differs")
        for col, name in enumerate(COLUMNS[1:3], 1):  # factor and radius: exact to round-off
            worst = max(abs(a[col] - b[col]) / b[col] for a, b in zip(now, ref))
            self.assertLess(worst, 1e-12, "%s differs by %g (relative)" % (name, worst))
        for lo, name in ((3, "position"), (6, "velocity"), (9, "spin")):
            scale = max(abs(b[c]) for b in ref for c in range(lo, lo + 3))
            worst = max(abs(a[c] - b[c]) for a, b in zip(now, ref) for c in range(lo, lo + 3))
            self.assertLess(worst, 1e-9 * scale, "%s differs by %g (scale %g)" % (name, worst, scale))


if __name__ == "__main__":
    if "--write" in sys.argv:
        rows, _ = trajectory()
        with open(REFERENCE, "w") as f:
            f.write(",".join(COLUMNS) + "\n")
            for r in rows:
                f.write("%d," % r[0] + ",".join("%.17g" % x for x in r[1:]) + "\n")
        print("wrote %d entities to %s" % (len(rows), os.path.relpath(REFERENCE)))
    else:
        unittest.main()
