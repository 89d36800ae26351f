"""Checks of the shared helpers against values known by construction (python3 -m unittest mcgtools.selftest)."""
import math
import os
import random
import re
import tempfile
import unittest

from . import revision, stats, stl, tables


class Stats(unittest.TestCase):
    def test_linear_record_has_its_slope_and_no_scatter(self):
        rows = [(0.01 * k, 0.5 + 0.2 * 0.01 * k) for k in range(300)]
        r, se, t0, t1 = stats.discharge_rate(rows, 0.1, None, 5)
        self.assertAlmostEqual(r, 0.2, places=12)
        self.assertLess(se, 1e-12)
        self.assertEqual((t0, t1), (0.1, rows[-1][0]))

    def test_block_error_is_the_scatter_of_block_rates(self):
        # five blocks of known, different slopes: the error is the standard error of their mean
        slopes = [1.0, 2.0, 3.0, 4.0, 5.0]
        t, y, m = [], [], 0.0
        for k, s in enumerate(slopes):
            for j in range(20):
                t.append(k + j / 19.0 * 0.999)
                y.append(m + s * (t[-1] - k))
            m = y[-1]
        _, se = stats.block_slope(t, y, 5)
        self.assertAlmostEqual(se, math.sqrt(2.5 / 5), places=9)
        mean, se2 = stats.mean_stderr(slopes)
        self.assertEqual(mean, 3.0)
        self.assertAlmostEqual(se2, se, places=9)

    def test_noise_error_covers_the_true_slope(self):
        rng = random.Random(7)
        rows = [(0.001 * k, 0.05 * 0.001 * k + rng.gauss(0.0, 1e-4)) for k in range(2000)]
        r, se, _, _ = stats.discharge_rate(rows, 0.0, None, 5)
        self.assertGreater(se, 0.0)
        self.assertLess(abs(r - 0.05), 4 * se + 1e-4)

    def test_too_short_a_window_is_refused(self):
        with self.assertRaises(ValueError):
            stats.discharge_rate([(0.0, 0.0), (1.0, 1.0)], 0.0, None, 5)


class Tables(unittest.TestCase):
    def test_table_skips_comments_and_text(self):
        with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
            f.write("# time mass\n\n0 1\nStep Atoms\n1 2.5\n")
        self.assertEqual(tables.read_table(f.name), [[0.0, 1.0], [1.0, 2.5]])
        os.unlink(f.name)

    def test_dump_reads_the_first_snapshot(self):
        snap = "ITEM: TIMESTEP\n{s}\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n" \
               "ITEM: ATOMS id type radius f_cgFactor\n1 1 0.001 2\n2 1 0.0005 1\n"
        with tempfile.NamedTemporaryFile("w", suffix=".dump", delete=False) as f:
            f.write(snap.format(s=0) + snap.format(s=100).replace(" 2\n2 1", " 4\n2 1"))
        cols, rows = tables.read_dump(f.name)
        self.assertEqual(cols, ["id", "type", "radius", "f_cgFactor"])
        self.assertEqual(rows, [[1.0, 1.0, 0.001, 2.0], [2.0, 1.0, 0.0005, 1.0]])
        self.assertEqual(tables.dump_columns(f.name)["radius"], [0.001, 0.0005])
        os.unlink(f.name)


class Stl(unittest.TestCase):
    def normals(self, text):
        return [tuple(float(x) for x in m) for m in re.findall(r"facet normal (\S+) (\S+) (\S+)", text)]

    def test_normals_follow_the_vertex_order(self):
        self.assertEqual(self.normals(stl.stl_text(stl.rect(0, 1, 0, 2, 0.5))), [(0, 0, 1)] * 2)
        self.assertEqual(self.normals(stl.stl_text(stl.square_x(0.3, 0.1))), [(1, 0, 0)] * 2)

    def test_band_is_closed_and_outward(self):
        tris = stl.band(0.01, 0.0, 0.02, 0.05, 12)
        edges = {}
        for t in tris:
            for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
                key = tuple(sorted((tuple(round(x, 12) for x in a), tuple(round(x, 12) for x in b))))
                edges[key] = edges.get(key, 0) + 1
        # inner edges are shared by two triangles; only the two rims are open
        self.assertTrue(all(n in (1, 2) for n in edges.values()))
        self.assertEqual(sum(1 for n in edges.values() if n == 1), 24)
        for (nx, ny, _), t in zip(self.normals(stl.stl_text(tris)), tris):
            cx, cy = sum(p[0] for p in t) / 3, sum(p[1] for p in t) / 3
            self.assertGreater(nx * cx + ny * cy, 0.0)  # every facet faces away from the axis


class Revision(unittest.TestCase):
    def test_revision_of_this_checkout(self):
        rev = revision.git_revision()
        self.assertTrue(rev == "?" or re.match(r"^[0-9a-f]{7,}(\+uncommitted)?$", rev), rev)
        self.assertEqual(revision.git_revision(root=tempfile.gettempdir()), "?")


if __name__ == "__main__":
    unittest.main()
