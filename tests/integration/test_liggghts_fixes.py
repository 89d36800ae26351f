"""The project's fixes of LIGGGHTS 3.8.0 bugs (scripts/patches/): each is checked on the
behaviour a user met."""
import os
import subprocess
import tempfile
import time
import unittest

import mcg_harness as H

BAD_INPUT = "atom_style granular\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\nfix cg all mcg/factor dp -1\n"


class ErrorMessages(unittest.TestCase):
    def test_error_output_ends_cleanly(self):
        """0004-error-special-message-lifetime.patch. Break caught: Error::all printing the
        'tip of the day' / 'comment from the off' from a destroyed std::string (garbage bytes
        after about one error in five). LIGGGHTS seeds that draw with the time in seconds, so
        the runs are spread over distinct seconds until one has printed such a message; every
        run's output must be clean UTF-8 text whose lines after the ERROR line are the message
        and its continuation."""
        wd = tempfile.mkdtemp(prefix="mcgerr-")
        with open(os.path.join(wd, "in.bad"), "w") as f:
            f.write(BAD_INPUT)
        specials, runs, t_end = 0, 0, time.time() + 90
        while time.time() < t_end and (specials < 2 or runs < 12):
            p = subprocess.run([H.binary(), "-in", "in.bad", "-echo", "none", "-log", "none"], cwd=wd,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
            runs += 1
            text = p.stdout.decode("utf-8")  # raises on bytes that are not UTF-8
            for ch in text:
                self.assertTrue(ch in "\n\t" or ord(ch) >= 32, "control byte %r in the output:\n%s" % (ch, text))
            lines = text.splitlines()
            k = [i for i, l in enumerate(lines) if l.startswith("ERROR:")]
            self.assertEqual(len(k), 1, text)
            self.assertIn("'dp' of type 1 must be > 0", lines[k[0]])
            rest = [l for l in lines[k[0] + 1:] if l.strip()]
            if rest:
                specials += 1
                self.assertTrue(rest[0].startswith(("Tip of the day: ", "Comment from the off: ")), text)
                self.assertTrue(rest[-1].endswith(")"), text)  # the message closes with its (file:line)
            time.sleep(max(0.0, 1.05 - (time.time() % 1.0)))  # the next run in the next second
        self.assertGreaterEqual(specials, 1, "no run printed a special message in %d runs" % runs)


class ScreenNone(unittest.TestCase):
    def test_hopper_runs_without_screen(self):
        """0005-mesh-reader-without-screen.patch. Break caught: '-screen none' crashing in
        InputMeshTri::meshtrifile (a print to the null screen). The rectangular hopper's
        input reads its STL meshes and runs a short uniform-CG fill and discharge."""
        out = tempfile.mkdtemp(prefix="mcgscreen-")
        cmd = [H.binary(), "-in", "in.rectangular_hopper", "-screen", "none", "-log", os.path.join(out, "log"),
               "-var", "out", out, "-var", "mode", "cg", "-var", "l", "6", "-var", "tend", "0.04"]
        p = subprocess.run(cmd, cwd=os.path.join(H.ROOT, "examples", "rectangular_hopper"), stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=600)
        self.assertEqual(p.returncode, 0, p.stdout.decode(errors="replace")[-3000:])
        self.assertEqual(p.stdout.strip(), b"", "something was printed with -screen none")
        with open(os.path.join(out, "log")) as f:
            log = f.read()
        self.assertIn("model hooke/cg (wall, fix floor)", log[-20000:])  # the floor mesh was read and used
        self.assertIn("MCG discharged", log[-2000:])
        self.assertGreater(len(H.read_table(os.path.join(out, "discharge.txt"))), 1)


if __name__ == "__main__":
    unittest.main(verbosity=2)
