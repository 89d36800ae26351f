"""The examples as smoke tests: the rectangular hopper discharges and refines at its small
size, and its parameter check refuses bad variants before anything runs."""
import math
import os
import subprocess
import tempfile
import unittest

import mcg_harness as H

def run_example(name, var, timeout, out=None):
    out = out or tempfile.mkdtemp(prefix="mcg%s-" % name.split("_")[0])
    cmd = ["stdbuf", "-o0", H.binary(), "-in", "in." + name, "-echo", "none", "-log", os.path.join(out, "log"),
           "-var", "out", out]
    for k, v in zip(var[::2], var[1::2]):
        cmd += ["-var", k, v]
    p = subprocess.run(cmd, cwd=os.path.join(H.ROOT, "examples", name), stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=timeout)
    return out, p.stdout.decode(errors="replace")


def hopper(*var, timeout=900, out=None):
    return run_example("rectangular_hopper", var, timeout, out)


def conical(*var, timeout=900):
    return run_example("conical_hopper", var, timeout)


def rate_band():
    """(mean, standard deviation, seeds) of the committed seeds' rates (rect_rate_band.csv,
    made by rate_band.py)"""
    rates = []
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "rect_rate_band.csv")) as f:
        for line in f:
            if line.startswith("#") or line.startswith("seed"):
                continue
            rates.append(float(line.split(",")[1]))
    m = sum(rates) / len(rates)
    sd = math.sqrt(sum((r - m) ** 2 for r in rates) / (len(rates) - 1))
    return m, sd, len(rates)


class RectangularHopper(unittest.TestCase):
    # the rate may leave the seeds' mean by this many of their standard deviations
    BAND_SD = 4.0

    def test_mcg_small_discharges_and_refines(self):
        """The main example (MCG 4/2/1, small, defaults) for 0.06 s of discharge: it refines,
        loses nothing, and discharges at the rate its seeds give (rate_band.py: the steady
        rate over 0.02-0.06 s of six fillings; this run is the first). Break caught: a change
        of the contact model, the transitions or the zones that moves the rate by more than
        the band (4 standard deviations of the seeds, printed below)."""
        from rate_band import TEND, rate_of
        out, text = hopper("mode", "mcg", "tend", str(TEND))
        self.assertNotIn("ERROR", text)
        rows = H.read_table(os.path.join(out, "discharge.txt"))
        self.assertGreater(rows[-1][1], 1e-4, "nothing discharged")
        self.assertGreater(rows[-1][3], 10, "nothing refined near the orifice")
        self.assertNotIn("entities lost", text)
        r, _, _ = rate_of(out)
        m, sd, n = rate_band()
        print("rate %.5f kg/s; the %d seeds %.5f +- %.5f (sd), band +-%.1f %%" % (
            r, n, m, sd, 100 * self.BAND_SD * sd / m))
        self.assertLess(abs(r - m), self.BAND_SD * sd,
                        "discharge rate %.5f kg/s outside the seeds' band %.5f +- %g x %.5f" % (r, m, self.BAND_SD, sd))

    def test_parameter_check(self):
        for var, msg in [(("mode", "foo"), "mode.foo.in"),
                         (("model", "foo"), "model.foo.defaults.in"),
                         (("mode", "cg", "l", "12"), "do not pass"),
                         (("mode", "mcg", "z1", "0.01", "z2", "0.02"), "z2 < z1"),
                         (("mode", "mcg", "z1", "0.5"), "above the fill height")]:
            with self.subTest(var=var):
                _, text = hopper(*var, timeout=60)
                self.assertIn(msg, text)
                self.assertNotIn("Setting up run", text)
        _, text = hopper("mode", "cg", "l", "6", "tend", "0.001", timeout=600)
        self.assertIn("expect choking", text)

    def test_hertz_material(self):
        # -var model hertz: hertz/cg with E 2.5e7 Pa, nu 0.3; the first table's shortest
        # contact is the factor-4 pair, whose Hertz collision time at 1 m/s is reported
        _, text = hopper("model", "hertz", "tfill", "0.005", "tend", "0.0005", timeout=300)
        line = [x for x in text.splitlines() if x.startswith("model hertz/cg: scaling l2, shortest")][0]
        d, v = 0.004, 1.0
        m = 2500.0 * math.pi / 6 * d ** 3 / 2
        es = 2.5e7 / (2 * (1 - 0.3 ** 2))
        tc = 2.0 * 1.4716 * (15 * m * v * v / (16 * es * math.sqrt(d / 4))) ** 0.4 / v
        self.assertIn("(factors 4 / 4, types 1-1)", line)
        self.assertAlmostEqual(float(line.split("collision time")[1].split()[0]) / tc, 1.0, delta=2e-3)


class MixedBed(unittest.TestCase):
    def test_settling_bed_counts_and_energy(self):
        """the README's mixed bed (factors 1 and 2 of a 1 mm primary) at a short settling
        time. Breaks caught: a factor not taken from the diameter (the level set), primaries
        not counted as l^3 per entity, a scaling that injects energy (the kinetic energy is
        bounded by the potential energy the bed can have released: M g times the box height)"""
        out, text = run_example("mixed_bed", ("tsettle", "0.03", "trest", "0.01"), 600)
        self.assertNotIn("ERROR", text)
        w = [l for l in text.splitlines() if l.startswith("MCG entities ")][-1].split()
        n, rep, ke, rke = float(w[2]), float(w[4]), float(w[6]), float(w[8])
        l1, n1, l2, n2, mass = H.marked(text, "levels")
        self.assertEqual(sorted((l1, l2)), [1.0, 2.0])
        self.assertEqual(n1 + n2, n)
        self.assertEqual(rep, n1 * l1 ** 3 + n2 * l2 ** 3)
        self.assertGreater(min(n1, n2), 100)
        # mass: each entity l^3 primaries of 2500 kg/m^3, 1 mm
        mp = 2500 * math.pi / 6 * 1e-3 ** 3
        self.assertLess(abs(mass - rep * mp), 1e-12 * mass)
        self.assertGreaterEqual(ke, 0.0)
        self.assertLess(ke + rke, mass * 9.81 * 0.04)


class Checkpoints(unittest.TestCase):
    def test_continued_run_gives_the_same_records(self):
        """-var ckpt writes checkpoints, -var cont 1 goes on from one (mcgtools/longrun.py runs
        the long validations so). Break caught: a continued run that restarts the clock of
        discharge.txt, refills the hopper, or loses the outlet's count. A uniform-CG l = 6
        hopper: the continued records equal the uninterrupted run's in time, mass and
        entities (the kinetic energy only to its scatter: LIGGGHTS rebuilds lists at a restart)"""
        from mcgtools import longrun
        out, text = hopper("mode", "cg", "l", "6", "tend", "0.08", "ckpt", "0.04", timeout=300)
        self.assertNotIn("ERROR", text)
        full = H.read_table(os.path.join(out, "discharge.txt"))
        step, restart = longrun.checkpoints(out)[0]
        dt = 3.2e-6 * 6
        t_ck = (step - round(0.25 / dt)) * dt
        self.assertTrue(0.0 < t_ck < 0.08, t_ck)  # restart files come at multiples of the interval in steps
        longrun.truncate_records(out, t_ck)
        self.assertLess(len(H.read_table(os.path.join(out, "discharge.txt"))), len(full))
        _, text = hopper("mode", "cg", "l", "6", "tend", "0.08", "ckpt", "0.04", "cont", "1", "restartfile", restart,
                         timeout=300, out=out)
        self.assertNotIn("ERROR", text)
        cont = H.read_table(os.path.join(out, "discharge.txt"))
        self.assertEqual([r[:3] for r in cont], [r[:3] for r in full])
        self.assertGreater(full[-1][1], 0.0, "nothing discharged")


class ConicalHopper(unittest.TestCase):
    def test_mcg_refines_before_the_orifice(self):
        """a short MCG 8/4/2 discharge: grains reach the orifice only at the finest level,
        and the counted mass equals the mass that left the hopper. The zones sit low (12 and
        5 mm above the orifice entrance; the accuracy is the ladder's business, not this
        test's), so that most of the bed stays coarse: at the example's 30 / 15 mm nearly all of it is
        refined to 35,000 entities and the run takes 7-14 minutes"""
        out, text = conical("mode", "mcg", "tfill", "0.12", "tend", "0.06", "z1", "0.012", "z2", "0.005")
        self.assertNotIn("ERROR", text)
        self.assertNotIn("entities lost", text)
        rows = H.read_table(os.path.join(out, "discharge.txt"))
        self.assertGreater(rows[-1][1], 1e-5, "nothing discharged")
        self.assertGreater(rows[-1][3], 100, "nothing refined")
        # the last snapshot: everything in the orifice tube (z < 0.01 m) is at l = 2. A grain
        # still growing is refined too (break caught: a growing l = 4 grain that waited for its
        # regular size crossed the zones unrefined, 3 of 2,850 in the tube before)
        snaps = sorted((f for f in os.listdir(out) if f.startswith("snap.")), key=lambda f: int(f.split(".")[1]))
        lines = open(os.path.join(out, snaps[-1])).read().splitlines()
        k = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
        cols = lines[k].split()[2:]
        atoms = [dict(zip(cols, map(float, l.split()))) for l in lines[k + 1:]]
        tube = [a for a in atoms if a["z"] < 0.01]
        self.assertGreater(len(tube), 10)
        self.assertEqual(set(a["f_cgFactor"] for a in tube), {2.0}, "a coarse grain in the orifice tube")
        # and no entity left either zone above its target over the whole discharge
        for ref in ("ref1", "ref2"):
            self.assertIn("mcg/refine %s: 0 entities left the zone above its target so far" % ref, text)
        # mass balance: the mass at the opening = the mass left (every entity has its full
        # mass l^3 m_p, shrunk or not) + the mass counted through the outlet. An entity that
        # has crossed the outlet plane is counted at once and deleted at the next neighbour
        # build: one still below the plane in the last snapshot is in the count, not left
        mp = 2500 * math.pi / 6 * 160e-6 ** 3
        m0 = [float(l.split()[3]) for l in text.splitlines() if l.startswith("MCG opening with")]
        self.assertEqual(len(m0), 1)
        z_out = [float(l.split()[3]) for l in open(os.path.join(out, "outlet.stl")) if l.strip().startswith("vertex")]
        self.assertLess(max(z_out) - min(z_out), 1e-12, "the outlet is a plane")
        m_left = sum(a["f_cgFactor"] ** 3 for a in atoms if a["z"] >= z_out[0]) * mp
        self.assertAlmostEqual(rows[-1][0], 0.06, places=6)
        self.assertLess(abs(m0[0] * mp - m_left - rows[-1][1]), 1e-9 * m0[0] * mp)

    def test_parameter_check(self):
        for var, msg in [(("mode", "nocg"), "mode.nocg.in"),
                         (("mode", "cg", "l", "32"), "do not pass"),
                         (("mode", "mcg", "z1", "0.01", "z2", "0.02"), "z2 < z1"),
                         (("mode", "mcg", "z1", "0.04"), "not below the fill height"),
                         (("mode", "mcg", "l", "64"), "less than three grains")]:
            with self.subTest(var=var):
                _, text = conical(*var, timeout=60)
                self.assertIn(msg, text)
                self.assertNotIn("Setting up run", text)
        _, text = conical("mode", "cg", "l", "8", "tfill", "0.0001", "tend", "0.0001", timeout=300)
        self.assertIn("expect choking", text)


if __name__ == "__main__":
    unittest.main(verbosity=2)
