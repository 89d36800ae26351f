"""Verification tests of the DEM-CFD coupling (mcgDEMFoam with LIGGGHTS in-process).

Each test runs a small OpenFOAM case from tests/cfd/cases and asserts physics against a
closed-form prediction (physics/drag.h's formulas, re-derived here in Python):
  PackedBed         pressure drop through a fixed bed against Ergun, at two velocities;
                    void-fraction conservation; momentum balance particles <-> fluid
  SettlingSphere    one sphere settling in water reaches its terminal velocity
  FluidisedBed      water: pressure drop = buoyant weight / area above fluidisation, U_mf
                    against Ergun, and the same for a bed of l = 2 grains (CG equivalence)
  FluidisedBedGas   air: a slugging bed, pressure drop and U_mf (bounded, see the class)
  LeavingTheMesh    a particle that leaves the mesh is reported, the run goes on
  BadInput          missing dictionary, a CFD step that is not a multiple of the DEM step,
                    particles outside the mesh at the start
"""
import math
import os
import re
import unittest

import cfd_harness as C

RHO, NU = 1.2, 1.5e-5
MU = RHO * NU


def ergun_gradient(eps, d, U):
    s = 1.0 - eps
    return 150 * s * s * MU * U / (eps ** 3 * d * d) + 1.75 * s * RHO * U * U / (eps ** 3 * d)


def layer_mean(values, nx, ny, k):
    n = nx * ny
    return sum(values[k * n:(k + 1) * n]) / n


class PackedBed(unittest.TestCase):
    """1 mm spheres on a simple cubic lattice (eps = 1 - pi/6 in every bed cell), 4 mm cells,
    air at superficial velocity U from below, laminar; steady after 0.4 s"""

    def run_bed(self, U, coupling="semiImplicit", vf="porousCube", dt=None, dp=None):
        edits = {
            "0/U": [(r"uniform \(0 0 0\.1\)", "uniform (0 0 %g)" % U)],
            "constant/couplingProperties": [(r"momentumCoupling\s+\w+;", "momentumCoupling %s;" % coupling),
                                            (r"voidFractionModel\s+\w+;", "voidFractionModel %s;" % vf)]}
        if dt:
            edits["system/controlDict"] = [(r"^deltaT\s+\S+;", "deltaT %g;" % dt), (r"^endTime\s+\S+;", "endTime 0.02;"),
                                           (r"^writeInterval\s+\S+;", "writeInterval 0.02;")]
            edits["in.liggghts"] = [(r"^timestep\s+\S+", "timestep %g" % (dt / 2))]
        if dp:
            edits["in.liggghts"] = [(r"^variable dp index 0.001", "variable dp index %g" % dp)]
        wd = C.prepare("packed_bed", edits)
        out = C.run(wd)
        t = C.last_time(wd)
        p = C.read_internal_field(os.path.join(wd, t, "p"))
        a = C.read_internal_field(os.path.join(wd, t, "voidfraction"))
        return wd, out, p, a

    def check_ergun(self, U):
        wd, out, p, a = self.run_bed(U)
        # cell layers k = 3 .. 11 lie inside the bed (z = 12 .. 48 mm); compare layers 4 and 10
        eps4, eps10 = layer_mean(a, 5, 5, 4), layer_mean(a, 5, 5, 10)
        self.assertAlmostEqual(eps4, 1 - math.pi / 6, places=9)
        self.assertAlmostEqual(eps10, 1 - math.pi / 6, places=9)
        # kinematic p: dp/dz = rho * (p10 - p4) / (6 cells * 4 mm)
        grad = RHO * (layer_mean(p, 5, 5, 4) - layer_mean(p, 5, 5, 10)) / 0.024
        expect = ergun_gradient(1 - math.pi / 6, 1e-3, U)
        print("U %.3g m/s: dp/dz %.5g Pa/m, Ergun %.5g Pa/m, ratio %.5f" % (U, grad, expect, grad / expect))
        # measured within 0.02 %: a drag law off by a few per cent (a wrong porosity exponent,
        # d_g for d_p) fails
        self.assertLess(abs(grad / expect - 1), 0.005)
        rep = C.coupling_report(out)
        # void fraction conservation: sum (1 - eps) V = particle volume (no clipping, all inside)
        self.assertLess(abs(rep["solid"] / rep["particles"] - 1), 1e-10)
        self.assertAlmostEqual(rep["particles"], 16000 * math.pi / 6 * 1e-9, delta=1e-15)
        return rep

    def test_ergun_low_velocity(self):
        self.check_ergun(0.05)

    def test_ergun_high_velocity(self):
        self.check_ergun(0.3)

    def test_momentum_balance_explicit(self):
        """explicit exchange: the drag on all particles and the fluid's source are opposite,
        to round-off"""
        # explicit exchange needs beta dt / (rho eps) < 1: a shorter step
        wd, out, p, a = self.run_bed(0.1, coupling="explicit", dt=2e-4)
        rep = C.coupling_report(out)
        fz = rep["drag"][2]
        self.assertGreater(fz, 0.0)
        for d in range(3):
            self.assertLess(abs(rep["drag"][d] + rep["source"][d]), 1e-12 * abs(fz) + 1e-18)

    def test_k_epsilon(self):
        """the standard k-epsilon model (fluid-fraction weighted) runs in the coupled solver: it
        makes a positive eddy viscosity, and the bed's drag still sets the pressure drop"""
        wd = C.prepare("packed_bed", {"constant/turbulenceProperties": [
            (r"simulationType\s+laminar;", "simulationType RAS;\nRAS { RASModel kEpsilon; turbulence on; printCoeffs on; }")]})
        out = C.run(wd)
        self.assertIn("kEpsilon", out)
        t = C.last_time(wd)
        nut = C.read_internal_field(os.path.join(wd, t, "nut"))
        self.assertGreater(max(nut), 0.0)
        p = C.read_internal_field(os.path.join(wd, t, "p"))
        grad = RHO * (layer_mean(p, 5, 5, 4) - layer_mean(p, 5, 5, 10)) / 0.024
        self.assertLess(abs(grad / ergun_gradient(1 - math.pi / 6, 1e-3, 0.1) - 1), 0.05)

    def test_parallel_equals_serial(self):
        """mpirun -np 2: OpenFOAM decomposed in z across the bed, LIGGGHTS on the same ranks;
        the total drag and the void fraction match the serial run"""
        wd1 = C.prepare("packed_bed")
        r1 = C.coupling_report(C.run(wd1))
        wd2 = C.prepare("packed_bed")
        r2 = C.coupling_report(C.run(wd2, np=2))
        self.assertLess(abs(r2["drag"][2] / r1["drag"][2] - 1), 1e-6)
        self.assertLess(abs(r2["solid"] / r2["particles"] - 1), 1e-10)
        self.assertAlmostEqual(r2["particles"], r1["particles"], delta=1e-12 * r1["particles"])

    def test_void_fraction_models_conserve_volume(self):
        for vf in ("centre", "divided"):
            with self.subTest(model=vf):
                wd, out, p, a = self.run_bed(0.1, vf=vf)
                rep = C.coupling_report(out)
                self.assertLess(abs(rep["solid"] / rep["particles"] - 1), 1e-10)
        # porousCube with grains larger than a cell (10 mm grains, cube edge 8.1 mm, on 4 mm
        # cells: a coarse grain on a mesh that is not coarsened with it) spreads over all the
        # cells it covers, and still conserves the volume (cells inside a cube are solid:
        # their void fraction is clipped to alphaMin, which the conservation sum does not see)
        with self.subTest(model="porousCube, grains of 2.5 cells"):
            wd, out, p, a = self.run_bed(0.1, dp=0.01)
            rep = C.coupling_report(out)
            self.assertLess(abs(rep["solid"] / rep["particles"] - 1), 1e-10)


def terminal_velocity(rho_p, d, rho, mu, g):
    """(rho_p - rho) g = 3/4 Cd(Re) rho u^2 / d, Schiller-Naumann Cd, by bisection"""
    def cd(re):
        return 0.44 if re > 1000 else 24 / re * (1 + 0.15 * re ** 0.687)
    lo, hi = 0.0, 10.0
    for _ in range(200):
        m = 0.5 * (lo + hi)
        if (rho_p - rho) * g - 0.75 * cd(rho * d * m / mu) * rho * m * m / d > 0:
            lo = m
        else:
            hi = m
    return 0.5 * (lo + hi)


def settled(test, wd):
    """the sphere's vertical velocities after 0.15 s (settling.txt) and their mean sinking speed"""
    with open(os.path.join(wd, "settling.txt")) as f:
        rows = [list(map(float, l.split())) for l in f if not l.startswith("#")]
    late = [r[2] for r in rows if r[0] >= 0.15]
    test.assertGreater(len(late), 20)
    return late, -sum(late) / len(late)


class SettlingSphere(unittest.TestCase):
    """one 0.5 mm glass sphere released in a water column (10 mm cells, eps -> 1): it reaches
    the Wen-Yu / Schiller-Naumann terminal velocity with buoyancy from the pressure gradient"""

    def test_terminal_velocity(self):
        wd = C.prepare("settling")
        out = C.run(wd)
        late, v = settled(self, wd)
        ut = terminal_velocity(2500, 5e-4, 1000, 1e-3, 9.81)
        print("settling: %.5f m/s, prediction %.5f m/s (Re %.1f), ratio %.4f" % (v, ut, 1000 * 5e-4 * ut / 1e-3, v / ut))
        self.assertLess(abs(v / ut - 1), 0.02)
        # steady: no drift over the late window
        self.assertLess(max(late) - min(late), 0.005 * ut)


def difelice_terminal_velocity(rho_p, d, rho, mu, g):
    """one sphere in an unbounded fluid under Di Felice's drag (eps = 1: Cd = (0.63 +
    4.8 / sqrt(Re))^2) with buoyancy: (rho_p - rho) g pi d^3 / 6 = Cd rho pi d^2 u^2 / 8"""
    lo, hi = 1e-9, 10.0
    for _ in range(200):
        u = 0.5 * (lo + hi)
        re = rho * d * u / mu
        cd = (0.63 + 4.8 / math.sqrt(re)) ** 2
        if cd * rho * u * u / 8.0 * 6.0 / d > (rho_p - rho) * g:
            hi = u
        else:
            lo = u
    return 0.5 * (lo + hi)


class SettlingSphereDiFelice(unittest.TestCase):
    """the same sphere under the second drag law (dragProps { dragModel diFelice; }, one file pair): its
    terminal velocity is Di Felice's, which differs from Schiller-Naumann's by some per cent"""

    def test_terminal_velocity(self):
        wd = C.prepare("settling", {"constant/couplingProperties": [(r"^dragProps\s.*$", "dragProps { dragModel diFelice; }")]})
        out = C.run(wd)
        self.assertIn("drag model diFelice", out)
        late, v = settled(self, wd)
        ut = difelice_terminal_velocity(2500, 5e-4, 1000, 1e-3, 9.81)
        us = terminal_velocity(2500, 5e-4, 1000, 1e-3, 9.81)
        print("settling (Di Felice): %.5f m/s, prediction %.5f m/s, ratio %.4f (Schiller-Naumann %.5f)" % (v, ut, v / ut, us))
        self.assertLess(abs(v / ut - 1), 0.02)
        self.assertGreater(abs(ut / us - 1), 0.03, "the two laws should differ here, or the test cannot tell them apart")


class SettlingSphereBuoyancy(unittest.TestCase):
    """the same sphere with the force models (drag buoyancy): Archimedes' force from g instead
    of the pressure gradient gives the same terminal velocity (without buoyancy the sphere
    would fall 1.4 times as fast)"""

    def test_terminal_velocity(self):
        wd = C.prepare("settling", {"constant/couplingProperties": [
            (r"^forceModels\s+\([^)]*\);", "forceModels (drag buoyancy);")]})
        out = C.run(wd)
        self.assertIn("force model buoyancy", out)
        self.assertNotIn("force model pressureGradient", out)
        late, v = settled(self, wd)
        ut = terminal_velocity(2500, 5e-4, 1000, 1e-3, 9.81)
        print("settling (buoyancy model): %.5f m/s, prediction %.5f m/s, ratio %.4f" % (v, ut, v / ut))
        self.assertLess(abs(v / ut - 1), 0.02)


def ergun_umf(eps, d, rho_p, rho=RHO, mu=MU, g=9.81):
    """superficial velocity at which Ergun's pressure drop equals the bed's buoyant weight"""
    a = 150 * (1 - eps) ** 2 * mu / (eps ** 3 * d * d)
    b = 1.75 * (1 - eps) * rho / (eps ** 3 * d)
    c = (1 - eps) * (rho_p - rho) * g
    return (-a + math.sqrt(a * a + 4 * b * c)) / (2 * b)


def fit_quadratic(points):
    """least squares of y = c + a x + b x^2 over (x, y) points: (c, a, b)"""
    n = [[sum(x ** (i + j) for x, _ in points) for j in range(3)] for i in range(3)]
    r = [sum(y * x ** i for x, y in points) for i in range(3)]
    for k in range(3):  # Gaussian elimination with partial pivoting
        q = max(range(k, 3), key=lambda i: abs(n[i][k]))
        n[k], n[q], r[k], r[q] = n[q], n[k], r[q], r[k]
        for i in range(k + 1, 3):
            f = n[i][k] / n[k][k]
            n[i] = [a - f * b for a, b in zip(n[i], n[k])]
            r[i] -= f * r[k]
    s = [0.0, 0.0, 0.0]
    for k in (2, 1, 0):
        s[k] = (r[k] - sum(n[k][j] * s[j] for j in range(k + 1, 3))) / n[k][k]
    return tuple(s)


class FluidBed:
    """A bed of 1 mm glass spheres in a 12 x 12 mm column (tests/cfd/cases/fluidised_bed), the
    inlet velocity ramped from 0 to U_hold over 0.6 s and held. Below fluidisation the pressure
    drop follows the fixed bed, above it equals the bed's buoyant weight per area. Measured: the
    plateau (mean over a window of the hold), and U_mf where the fixed-bed fit meets it.
    The fit, dp = c + a U + b U^2 over the fixed-bed part of the ramp, takes the fluid column's
    acceleration during the ramp as the constant c (in water rho dU/dt sum h/eps, 3 % of the
    weight; in air nothing), so that a U + b U^2 is the steady fixed-bed drop."""

    A, H, RHOP = 1.44e-4, 0.08, 2500.0

    def run_bed(self, l, rho, nu, uhold, fit, lattice, window):
        edits = {"in.liggghts": [(r"^variable l   index 1", "variable l   index %d" % l),
                                 (r"^variable lattice index 1", "variable lattice index %d" % lattice)]}
        if rho != 1000.0:
            edits["constant/transportProperties"] = [(r"^nu .*", "nu %g;" % nu), (r"^rho .*", "rho %g;" % rho)]
            edits["0/U"] = [(r"\(0.6 \(0 0 0.03\)\) \(10 \(0 0 0.03\)\)", "(0.6 (0 0 %g)) (10 (0 0 %g))" % (uhold, uhold))]
        if window[1] != 1.8:
            edits["system/controlDict"] = [(r"^endTime         1.8;", "endTime %g;" % window[1]),
                                           (r"^writeInterval   1.8;", "writeInterval %g;" % window[1])]
        wd = C.prepare("fluidised_bed", edits)
        out = C.run(wd, timeout=3600)
        m = re.search(r"bed mass (\S+) kg in (\d+) grains of factor \S+, top (\S+) m", out)
        mass, top = float(m.group(1)), float(m.group(3))
        path = os.path.join(wd, "postProcessing", "pin", "0", "surfaceFieldValue.dat")
        rows = [list(map(float, x.split())) for x in open(path) if not x.startswith("#")]
        # pressure drop of the bed: inlet (kinematic) pressure minus the fluid column's hydrostatic part
        dp = [(uhold * min(r[0], 0.6) / 0.6, rho * (r[1] - 9.81 * self.H), r[0]) for r in rows]
        weight = mass * 9.81 * (1 - rho / self.RHOP) / self.A
        plateau = [p for U, p, t in dp if window[0] <= t <= window[1] + 1e-9]
        plateau = sum(plateau) / len(plateau)
        c, a, b = fit_quadratic([(U, p) for U, p, t in dp if t <= 0.6 and fit[0] <= U <= fit[1]])
        umf = (-a + math.sqrt(a * a + 4 * b * plateau)) / (2 * b)
        eps0 = 1 - mass / self.RHOP / (self.A * top)
        r = dict(weight=weight, plateau=plateau, umf=umf, eps0=eps0, ramp=c,
                 umf_ergun=ergun_umf(eps0, 1e-3, self.RHOP, rho=rho, mu=rho * nu), out=out)
        print("l=%d: plateau %.2f Pa, buoyant weight / area %.2f Pa (ratio %.4f); U_mf %.5f m/s measured, "
              "%.5f m/s by Ergun at the initial eps %.4f (ratio %.4f); ramp term %.3f of the weight"
              % (l, plateau, weight, plateau / weight, umf, r["umf_ergun"], eps0, umf / r["umf_ergun"], c / weight))
        return r


class FluidisedBed(FluidBed, unittest.TestCase):
    """Water (rho 1000, mu 1e-3), inlet to 0.03 m/s (2 U_mf of the lattice, 3 U_mf of a random
    packing): the bed fluidises homogeneously, as liquid-fluidised beds of glass do. Both beds
    are the same simple cubic lattice (porosity 1 - pi/6, the same void fraction in every cell),
    made of l = 1 or of l = 2 grains (volume-based CG scaling): the beds differ in their grains
    only. The lattice lifts at U_mf and breaks up within about 0.5 s of the ramp's end (the
    l = 2 bed, 360 grains, swings by some per cent of the weight); the plateau is the mean over
    1.2-1.8 s."""

    def test_fluidisation_and_cg_equivalence(self):
        water = dict(rho=1000.0, nu=1e-6, uhold=0.03, fit=(0.002, 0.008), lattice=1, window=(1.2, 1.8))
        r1 = self.run_bed(1, **water)
        r2 = self.run_bed(2, **water)
        for r in (r1, r2):
            self.assertAlmostEqual(r["eps0"], 1 - math.pi / 6, delta=0.002)
            # above fluidisation the pressure drop carries the bed's buoyant weight
            self.assertLess(abs(r["plateau"] / r["weight"] - 1), 0.03)
            # the measured minimum fluidisation velocity against Ergun's at the lattice's porosity
            self.assertLess(abs(r["umf"] / r["umf_ergun"] - 1), 0.03)
        # CG equivalence: the l = 2 bed gives the l = 1 bed's pressure drop and U_mf
        print("l=2 / l=1: plateau %.4f, U_mf %.4f" % (r2["plateau"] / r1["plateau"], r2["umf"] / r1["umf"]))
        self.assertLess(abs(r2["plateau"] / r1["plateau"] - 1), 0.03)
        self.assertLess(abs(r2["umf"] / r1["umf"] - 1), 0.03)


class FluidisedBedGas(FluidBed, unittest.TestCase):
    """Air (rho 1.2, mu 1.8e-5), 3.42 g poured at random, inlet to 0.9 m/s (1.5 U_mf): in this
    column of 3 x 3 cells the gas-fluidised bed slugs (the pressure drop swings by 15 % of the
    weight) and falls back on the plate, which then carries part of its weight."""

    def test_gas_fluidisation(self):
        r = self.run_bed(1, rho=1.2, nu=1.5e-5, uhold=0.9, fit=(0.1, 0.35), lattice=0, window=(0.7, 1.2))
        # KNOWN GAP in gas: the plateau is 0.92 of the buoyant weight per area (0.957 at 1.2 m/s
        # in the earlier 5 x 5 cell column):
        # the slugging bed rests on the plate part of the time, the grains in its partly filled
        # surface cells then getting 0.35-0.76 of their weight from the fluid (measured per
        # layer). Held at its measured value, 0.9192 (seeded pour, one rank), within 0.01: a
        # drift either way fails (a drag or pressure force off by a few per cent, or a change
        # that closes the gap without being meant to). The water bed above, which fluidises
        # homogeneously, meets 3 %.
        self.assertAlmostEqual(r["plateau"] / r["weight"], 0.9192, delta=0.01)
        # U_mf against Ergun at the poured bed's porosity (measured 0.619 against 0.626 m/s)
        self.assertLess(abs(r["umf"] / r["umf_ergun"] - 1), 0.03)


class LeavingTheMesh(unittest.TestCase):
    def test_particle_leaving_is_reported_and_run_goes_on(self):
        """a sphere shot upward out of the top of the water column (the DEM box reaches above
        the CFD mesh):
        the solver reports it, gives it no fluid force, and the run finishes"""
        wd = C.prepare("settling", {
            "in.liggghts": [(r"block 0 0.03 0 0.03 0 0.15 units box", "block 0 0.03 0 0.03 0 0.3 units box"),
                            (r"single 0.015 0.015 0.14 units box", "single 0.015 0.015 0.1497 units box"),
                            (r"^fix  integr all nve/sphere", "velocity all set 0 0 2\nfix  integr all nve/sphere")],
            "system/controlDict": [(r"^endTime\s+\S+;", "endTime 0.05;"), (r"^writeInterval\s+\S+;", "writeInterval 0.05;")]})
        out = C.run(wd)
        self.assertIn("1 particle(s) outside the CFD mesh", out)
        self.assertIn("End", out)
        rows = [list(map(float, l.split())) for l in open(os.path.join(wd, "settling.txt")) if not l.startswith("#")]
        self.assertGreater(rows[-1][1], 0.15)  # it did leave


def u_channel_mesh():
    """blockMeshDict of a U: two 10 x 10 x 20 mm arms (x 0-10 and 20-30 mm) on a 30 x 10 x 10 mm
    base, 5 mm cells, open at the arms' tops; the 10 mm gap between the arms is outside the mesh"""
    xs, ys, zs = (0, 10, 20, 30), (0, 10), (0, 10, 30)
    v = lambda i, j, k: 8 * k + 4 * j + i
    verts = " ".join("(%d %d %d)" % (x, y, z) for z in zs for y in ys for x in xs)
    def hexa(i, k, nz):
        ids = (v(i, 0, k), v(i + 1, 0, k), v(i + 1, 1, k), v(i, 1, k),
               v(i, 0, k + 1), v(i + 1, 0, k + 1), v(i + 1, 1, k + 1), v(i, 1, k + 1))
        return "hex (%s) (2 2 %d) simpleGrading (1 1 1)" % (" ".join(map(str, ids)), nz)
    blocks = [hexa(i, 0, 2) for i in range(3)] + [hexa(0, 1, 4), hexa(2, 1, 4)]
    tops = ["(%d %d %d %d)" % (v(i, 0, 2), v(i + 1, 0, 2), v(i + 1, 1, 2), v(i, 1, 2)) for i in (0, 2)]
    return ("FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n"
            "convertToMeters 0.001;\nvertices ( %s );\nblocks ( %s );\n"
            "defaultPatch { name walls; type wall; }\n"
            "boundary ( outlet { type patch; faces ( %s ); } );\n") % (verts, " ".join(blocks), " ".join(tops))


def baffled_box_mesh():
    """blockMeshDict of two 10 x 10 x 10 mm blocks side by side in x whose vertices at x = 10 mm
    are not shared: a zero-thickness wall (baffle) between them, as the Wurster tube; 5 mm cells"""
    verts, blocks = [], []
    for x0, x1 in ((0, 10), (10, 20)):
        b = len(verts)
        verts += ["(%d %d %d)" % (x, y, z) for z in (0, 10) for x, y in ((x0, 0), (x1, 0), (x1, 10), (x0, 10))]
        blocks.append("hex (%s) (2 2 2) simpleGrading (1 1 1)" % " ".join(str(b + k) for k in range(8)))
    return ("FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n"
            "convertToMeters 0.001;\nvertices ( %s );\nblocks ( %s );\n"
            "defaultPatch { name walls; type wall; }\nboundary ( outlet { type patch; faces ( (4 5 6 7) ); } );\n"
            % (" ".join(verts), " ".join(blocks)))


class WalkStopsShort(unittest.TestCase):
    def run_jump(self, np):
        """a sphere flies at 20 m/s from one arm of a U-shaped mesh across the gap into the other
        in one CFD step (1 ms): a walk from its last cell toward it stops at the arm's wall. Only
        the buoyancy acts (no drag to stop it). Returns the output and its x after the step."""
        wd = C.prepare("settling", {
            "system/blockMeshDict": [(r"(?s)\A.*\Z", u_channel_mesh().replace("\\", "\\\\"))],
            "in.liggghts": [(r"single 0.015 0.015 0.14 units box", "single 0.005 0.005 0.025 units box"),
                            (r"^fix  integr all nve/sphere", "velocity all set 20 0 0\nfix  integr all nve/sphere"),
                            (r"^fix  out all print .*$",
                             'variable xx equal x[1]\nfix  out all print 10 "${t} ${xx}" file x.txt screen no title "# time_s x_m"')],
            "constant/couplingProperties": [(r"^forceModels\s+\([^)]*\);", "forceModels (buoyancy);")],
            "system/controlDict": [(r"^endTime\s+\S+;", "endTime 1e-3;"), (r"^writeInterval\s+\S+;", "writeInterval 1e-3;")]})
        open(os.path.join(wd, "system", "decomposeParDict"), "w").write(
            "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
            "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n")
        out = C.run(wd, np=np)
        rows = [l.split() for l in open(os.path.join(wd, "x.txt")) if not l.startswith("#")]
        return out, float(rows[-1][1])

    def test_volume_across_a_baffle(self):
        """a 2 mm sphere 0.4 mm from a baffle: part of its cube (porousCube) or of its points
        (divided) lies in the cell on the baffle's other side, which a walk from its own cell
        cannot reach; its whole volume is in the void fraction, at 1 and 2 ranks (the baffle
        between them)"""
        dp = 0.002
        vol = math.pi / 6 * dp ** 3
        for vf in ("porousCube", "divided"):
            for np in (1, 2):
                with self.subTest(model=vf, np=np):
                    wd = C.prepare("settling", {
                        "system/blockMeshDict": [(r"(?s)\A.*\Z", baffled_box_mesh())],
                        "in.liggghts": [(r"^variable dp index \S+", "variable dp index %g" % dp),
                                        (r"single 0.015 0.015 0.14 units box", "single 0.0096 0.005 0.005 units box")],
                        "constant/couplingProperties": [(r"^forceModels\s+\([^)]*\);", "forceModels (buoyancy);"),
                                                        (r"^voidFractionModel\s+\S+;", "voidFractionModel %s;" % vf)],
                        "system/controlDict": [(r"^endTime\s+\S+;", "endTime 1e-3;"),
                                               (r"^writeInterval\s+\S+;", "writeInterval 1e-3;")]})
                    open(os.path.join(wd, "system", "decomposeParDict"), "w").write(
                        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                        "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n")
                    rep = C.coupling_report(C.run(wd, np=np))
                    self.assertAlmostEqual(rep["particles"], vol, delta=1e-9 * vol)
                    self.assertLess(abs(rep["solid"] / rep["particles"] - 1), 1e-10)

    def test_particle_found_across_a_gap(self):
        """the particle is found in the other arm (at one rank: by a tree search after the walk
        stopped; at two ranks, one arm each, on the rank that holds it): no report of a particle
        outside the mesh, and its whole volume in the void fraction"""
        vol = math.pi / 6 * 0.0005 ** 3
        for np in (1, 2):
            with self.subTest(np=np):
                out, x = self.run_jump(np)
                self.assertGreater(x, 0.021)  # it is in the other arm (x 20-30 mm)
                self.assertLess(x, 0.029)
                self.assertFalse("outside the CFD mesh" in out,
                                 "\n".join(l for l in out.splitlines() if l.startswith("mcg coupling")))
                rep = C.coupling_report(out)
                self.assertAlmostEqual(rep["particles"], vol, delta=1e-9 * vol)
                self.assertLess(abs(rep["solid"] / rep["particles"] - 1), 1e-10)


class BadInput(unittest.TestCase):
    def test_missing_coupling_dictionary(self):
        wd = C.prepare("packed_bed")
        os.remove(os.path.join(wd, "constant", "couplingProperties"))
        out = C.run(wd, expect_fail=True)
        self.assertIn("couplingProperties", out)

    def test_unknown_drag_law_lists_the_valid_ones(self):
        wd = C.prepare("packed_bed", {"constant/couplingProperties": [(r"^dragProps\s.*$", "dragProps { dragModel stokes; }")]})
        out = C.run(wd, expect_fail=True)
        self.assertIn("stokes", out)
        for name in ("gidaspow", "diFelice"):
            self.assertIn(name, out)

    def test_drag_law_inside_drag_props(self):
        # the law is the drag force model's own setting: at the top level it is refused with
        # the line to write instead; without it the drag model says what it needs
        wd = C.prepare("packed_bed", {"constant/couplingProperties": [(r"^dragProps\s.*$", "dragModel gidaspow;")]})
        out = C.run(wd, expect_fail=True)
        self.assertIn("'dragModel' belongs inside dragProps", out)
        self.assertIn("dragProps { dragModel gidaspow; }", out)
        wd = C.prepare("packed_bed", {"constant/couplingProperties": [(r"^dragProps\s.*$", "")]})
        out = C.run(wd, expect_fail=True)
        self.assertIn("the force model 'drag' needs its law", out)

    def test_force_models_refused(self):
        cases = [("(drag lift)", ["Unknown forceModels type lift", "drag", "pressureGradient", "buoyancy"]),
                 ("(drag drag)", ["'drag' is listed twice"]),
                 ("(drag pressureGradient buoyancy)", ["both buoyancy and pressureGradient"])]
        for models, needles in cases:
            with self.subTest(models=models):
                wd = C.prepare("packed_bed", {"constant/couplingProperties": [
                    (r"^forceModels\s+\([^)]*\);", "forceModels %s;" % models)]})
                out = C.run(wd, expect_fail=True)
                for n in needles:
                    self.assertIn(n, out)

    def test_cfd_step_not_a_multiple(self):
        wd = C.prepare("packed_bed", {"system/controlDict": [(r"^deltaT\s+\S+;", "deltaT 1.3e-3;")]})
        out = C.run(wd, expect_fail=True)
        self.assertIn("is not a multiple of the DEM time step", out)

    def test_particles_outside_the_mesh(self):
        wd = C.prepare("packed_bed", {"in.liggghts": [
            (r"^run 0", "create_atoms 1 single 0.01 0.01 0.07 units box\nset atom 16001 diameter ${dp} density 2500\nrun 0")]})
        # the DEM box must hold the stray particle: make it taller than the CFD mesh
        path = os.path.join(wd, "in.liggghts")
        text = open(path).read().replace("block 0 0.02 0 0.02 0 0.06 units box", "block 0 0.02 0 0.02 0 0.08 units box", 1)
        open(path, "w").write(text)
        out = C.run(wd, expect_fail=True)
        self.assertIn("outside the CFD mesh at the start", out)
        self.assertTrue(re.search(r"1 of 16001 particles", out), out[-2000:])


if __name__ == "__main__":
    unittest.main(verbosity=2)
