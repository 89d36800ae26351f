"""The examples as smoke tests: the rectangular hopper discharges and refines at its small
size, and its parameter check refuses bad variants before anything runs."""
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mcg_harness as H  # noqa: E402

EX = os.path.join(H.ROOT, "examples", "rectangular_hopper")


def hopper(*var, timeout=900):
    out = tempfile.mkdtemp(prefix="mcghopper-")
    cmd = ["stdbuf", "-o0", H.binary(), "-in", "in.rectangular_hopper", "-echo", "none", "-log", os.path.join(out, "log"),
           "-var", "out", out]
    for k, v in zip(var[::2], var[1::2]):
        cmd += ["-var", k, v]
    p = subprocess.run(cmd, cwd=EX, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
    return out, p.stdout.decode(errors="replace")


class RectangularHopper(unittest.TestCase):
    def test_mcg_small_discharges_and_refines(self):
        out, text = hopper("mode", "mcg", "tend", "0.06")
        self.assertNotIn("ERROR", text)
        rows = H.read_table(os.path.join(out, "discharge.txt"))
        self.assertGreater(rows[-1][1], 1e-4, "nothing discharged")
        self.assertGreater(rows[-1][3], 10, "nothing refined near the orifice")
        self.assertNotIn("entities lost", text)

    def test_parameter_check(self):
        for var, msg in [(("mode", "foo"), "mode.foo.in"),
                         (("mode", "cg", "l", "12"), "do not pass"),
                         (("mode", "mcg", "z1", "0.01", "z2", "0.02"), "z2 < z1"),
                         (("mode", "mcg", "z1", "0.5"), "above the fill height")]:
            with self.subTest(var=var):
                _, text = hopper(*var, timeout=60)
                self.assertIn(msg, text)
                self.assertNotIn("Setting up run", text)
        _, text = hopper("mode", "cg", "l", "6", "tend", "0.001", timeout=600)
        self.assertIn("expect choking", text)


if __name__ == "__main__":
    unittest.main(verbosity=2)
