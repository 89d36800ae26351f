"""The README's quick-start input runs as written: the grains below the zone are refined,
the represented primaries stay exact, and the bed ends at rest with its children grown (at
the default growth rate, 0.03 % of the diameter per collision time, 95 of 3,910 were still
growing at 30,000 steps and 51 at 38,000: the block runs 40,000; the bound is 2 %)."""
import os
import unittest

import mcg_harness as H

MARK = "<!-- quickstart:"


def quickstart():
    text = open(os.path.join(H.ROOT, "README.md")).read()
    k = text.index(MARK)
    start = text.index("```\n", k) + 4
    return text[start:text.index("```", start)]


class QuickStart(unittest.TestCase):
    def test_runs_as_written(self):
        script = quickstart()
        self.assertIn("mcg/refine", script)
        wd, out = H.run(script, timeout=600)
        rows = []
        cols = None
        for line in out.splitlines():
            w = line.split()
            if w[:2] == ["Step", "Atoms"]:
                cols, rows = w, []  # the last run's table
                continue
            if w[:2] == ["Loop", "time"]:
                cols = None
            if cols and len(w) == len(cols):
                try:
                    rows.append([float(x) for x in w])
                except ValueError:
                    pass  # a message between thermo lines
        self.assertGreater(len(rows), 5)
        ins = [line for line in out.splitlines() if "a total of" in line and "inserted" in line]
        n0 = int(ins[-1].split("a total of")[1].split()[0])
        last = rows[-1]
        step, atoms, ke, primaries, growing, refinements = last[:6]
        self.assertEqual(primaries, 8 * n0, "represented primaries: 8 per inserted grain")
        self.assertGreater(refinements, 0.2 * n0, "too few grains refined")
        self.assertEqual(atoms, n0 + 7 * refinements, "each refinement adds 7 entities")
        self.assertLess(growing, 0.02 * atoms, "children still shrunk at the end: %d" % growing)
        self.assertLess(ke, 1e-6, "the bed has not come to rest (KE %g J)" % ke)
        self.assertTrue(os.path.exists(os.path.join(wd, "dump.40000.txt")))


if __name__ == "__main__":
    unittest.main()
