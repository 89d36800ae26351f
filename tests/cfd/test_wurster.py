"""The Wurster coater example: its generator (scripts/make_wurster.py) refuses bad geometry and
writes a closed, consistent mesh; a short MCG run (scripts/run_wurster.py) keeps every primary,
refines and coarsens in its zones, counts spray-zone residence per primary and reports its
time shares."""
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
GEN = os.path.join(ROOT, "scripts", "make_wurster.py")
RUN = os.path.join(ROOT, "scripts", "run_wurster.py")
from mcgtools import wurster as WP  # scripts/ is on PYTHONPATH


def generate(*args):
    out = tempfile.mkdtemp(prefix="mcgwurster-")
    p = subprocess.run([sys.executable, GEN, "--out", out] + list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    return out, p.returncode, p.stdout.decode()


def read_list(path):
    text = open(path).read()
    body = text[text.index("\n(", text.index("}")) + 2:text.rindex(")")]
    return body.split("\n")


class Generator(unittest.TestCase):
    def test_bad_geometry_is_refused(self):
        for args, msg in (
                (["--gap", "0.01", "--max-grain", "0.012"], "tube gap 0.01 m is smaller than the largest grain 0.012"),
                (["--refine-zone", "0.12", "0.1"], "refinement zone 0.12 x 0.1 (diameter x height) lies outside the vessel"),
                (["--spray-length", "0.2"], "spray zone"),
                (["--plate-zones", "0.015:11,0.021:0.9,0.035:0.45"], "do not tile the plate: the last outer radius 0.035 must equal the vessel radius 0.04"),
                (["--plate-zones", "0.015:11,0.012:0.9,0.04:0.45"], "increasing outer radii"),
                (["--plate-zones", "0.015:11,0.04"], "is not RADIUS:VELOCITY"),
                (["--tube-inner", "0.036"], "tube inner 0.036 < tube outer 0.034"),
                (["--tube-length", "0.3"], "must end inside the vessel height"),
                (["--min-grain", "0.004"], "need 0 < --min-grain 0.004 <= --max-grain 0.002"),
                (["--tube-segments", "4"], "--tube-segments 4: at least 8"),
                (["--count-height2", "0.5"], "counting plane at 0.5 above the tube entrance must lie inside the tube")):
            out, rc, text = generate(*args)
            self.assertNotEqual(rc, 0, args)
            self.assertIn(msg, text, args)
            shutil.rmtree(out)

    def test_tube_mesh_resolves_the_finest_grain_as_the_fine_mesh_does(self):
        # the tube's polygon deviates from the circle by ro (1 - cos(pi / n)): for coarser runs
        # fewer segments, but never a larger deviation relative to the finest grain than the
        # 2 mm mesh's (48 segments, the reference runs' mesh)
        ro = 0.017
        rel, tris = {}, {}
        for d in (0.002, 0.003, 0.004, 0.006, 0.008, 0.01):
            out, rc, text = generate("--max-grain", "0.01", "--min-grain", "%g" % d, "--tube-outer", "%g" % (2 * ro))
            self.assertEqual(rc, 0, text)
            stl = open(os.path.join(out, "meshes", "tube.stl")).read()
            verts = [tuple(float(x) for x in l.split()[1:]) for l in stl.splitlines() if l.strip().startswith("vertex")]
            outer = {round(math.degrees(math.atan2(y, x)), 6) for x, y, z in verts if abs(math.hypot(x, y) - ro) < 1e-9}
            n = len(outer)
            rel[d] = ro * (1 - math.cos(math.pi / n)) / d
            tris[d] = stl.count("endfacet")
            self.assertIn("tube mesh: %d segments" % n, open(os.path.join(out, "geometry.txt")).read())
            if d == 0.002:
                self.assertEqual(n, 48)
            shutil.rmtree(out)
        for d in rel:
            self.assertLessEqual(rel[d], rel[0.002] * (1 + 1e-9), d)
        ds = sorted(tris)
        self.assertTrue(all(tris[a] >= tris[b] for a, b in zip(ds, ds[1:])), tris)
        self.assertLess(tris[0.008], 0.6 * tris[0.002], tris)

    def test_mesh_is_closed_and_patches_complete(self):
        # the ladder's case as scripts/run_wurster.py writes it (generator + solver dictionaries)
        out = tempfile.mkdtemp(prefix="mcgwurster-")
        p = subprocess.run([sys.executable, RUN, "--size", "tiny", "--no-run", "--out", out], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT)
        self.assertEqual(p.returncode, 0, p.stdout.decode())
        pm = os.path.join(out, "constant", "polyMesh")
        faces = [l for l in read_list(os.path.join(pm, "faces")) if l.strip()]
        owner = [int(x) for x in read_list(os.path.join(pm, "owner")) if x.strip()]
        neigh = [int(x) for x in read_list(os.path.join(pm, "neighbour")) if x.strip()]
        self.assertEqual(len(faces), len(owner))
        ncell = max(owner) + 1
        count = [0] * ncell
        for c in owner + neigh:
            count[c] += 1
        self.assertEqual(set(count), {6}, "every cube has six faces")
        self.assertTrue(all(o < n for o, n in zip(owner, neigh)), "owner < neighbour on internal faces")
        self.assertEqual([o for o, _ in sorted(zip(owner, neigh))], owner[:len(neigh)], "upper-triangular order")
        bnd = open(os.path.join(pm, "boundary")).read()
        for patch in ("plate0", "plate1", "plate2", "nozzle", "outlet", "walls", "tube"):
            self.assertIn(patch, bnd)
        geo = open(os.path.join(out, "wurster_geometry.in")).read()
        for v in ("w_spray_r", "w_refine_h", "w_count_z", "w_tube_z0"):
            self.assertIn(v, geo)
        if shutil.which("checkMesh"):
            env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"), PWD=out)
            p = subprocess.run(["checkMesh"], cwd=out, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env)
            self.assertIn("Mesh OK", p.stdout.decode(), p.stdout.decode()[-2000:])
        shutil.rmtree(out)


    @unittest.skipUnless(shutil.which("decomposePar"), "needs OpenFOAM's decomposePar")
    def test_case_decomposes_for_two_ranks(self):
        # run_wurster.py --np 2 decomposes the fluid before it starts mcgDEMFoam -parallel: with
        # the OpenFOAM this project builds against (no scotch), into two halves across the vessel
        out = tempfile.mkdtemp(prefix="mcgwurster-np2-")
        p = subprocess.run([sys.executable, RUN, "--size", "tiny", "--no-run", "--np", "2", "--out", out],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        self.assertEqual(p.returncode, 0, p.stdout.decode())
        ncell = int(re.search(r"make_wurster: (\d+) cells", p.stdout.decode()).group(1))
        env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"), PWD=out)
        p = subprocess.run(["decomposePar", "-force"], cwd=out, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env)
        text = p.stdout.decode()
        self.assertEqual(p.returncode, 0, text[-2000:])
        self.assertNotIn("FOAM FATAL", text)
        cells = [int(x) for x in re.findall(r"Number of cells = (\d+)", text)]
        self.assertEqual(len(cells), 2, text[-2000:])  # per processor
        self.assertEqual(sum(cells), ncell)
        self.assertLess(abs(cells[0] - cells[1]), 0.05 * ncell, cells)
        for k in (0, 1):
            self.assertTrue(os.path.isdir(os.path.join(out, "processor%d" % k)))
        shutil.rmtree(out)


class ShortRun(unittest.TestCase):
    def test_mcg_4_2_1_keeps_primaries_and_counts_residence(self):
        out = tempfile.mkdtemp(prefix="mcgwurster-run-")
        p = subprocess.run([sys.executable, RUN, "--size", "tiny", "--mode", "mcg", "--l", "4", "--lmid", "2",
                            "--lmin", "1", "--tend", "0.02", "--tw0", "0.005", "--tw1", "0.02", "--set", "tsettle=0.02",
                            "--set", "zct=0.07", "--out", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=1500)
        text = p.stdout.decode()
        self.assertEqual(p.returncode, 0, text[-3000:])
        log = open(os.path.join(out, "log.mcgDEMFoam")).read()
        self.assertNotIn("FOAM FATAL", log)
        self.assertNotIn("ERROR", log)
        rows = WP.series(out)
        prim = {r[3] for r in rows}
        self.assertEqual(len(prim), 1, "primaries represented change: %s" % sorted(prim))
        self.assertGreater(len({r[2] for r in rows}), 1, "no refinement or coarsening happened")
        self.assertIn("refinements", open(os.path.join(out, "log.liggghts")).read())
        r = WP.analyse(out, 0.005, 0.02)
        self.assertGreater(r["mean_residence_s"], 0.0)
        # the fix's running mean equals the dump's per-primary mean at the window's end
        self.assertAlmostEqual(r["mean_residence_s"] / r["mean_residence_fix_s"], 1.0, places=6)
        self.assertLess(r["mean_residence_s"], 0.015 + 1e-12)
        for k in ("dem", "cfd", "coupling"):
            self.assertGreater(r[k], 0.0)
        shutil.rmtree(out)


class Continue(unittest.TestCase):
    def test_checkpoint_and_continue(self):
        """a run stopped after 0.12 s continues from its 0.1 s checkpoint (OpenFOAM fields +
        LIGGGHTS restart): the series goes on without a gap or a repeat, every primary is kept,
        the mass counted up the tube and the residence records carry over"""
        out = tempfile.mkdtemp(prefix="mcgwurster-cont-")
        base = [sys.executable, RUN, "--size", "tiny", "--mode", "cg", "--l", "4", "--tsettle", "0.1",
                "--tw0", "0.02", "--tw1", "0.3", "--out", out]
        p = subprocess.run(base + ["--tend", "0.12"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=1500)
        self.assertEqual(p.returncode, 0, p.stdout.decode()[-3000:])
        self.assertTrue(os.path.exists(os.path.join(out, "restart", "wurster.100000.restart")))
        before = WP.series(out)
        log = os.path.join(out, "log.mcgDEMFoam")
        cpu1, clock1 = WP.solver_cpu(log), WP.solver_cpu(log, clock="ClockTime")
        p = subprocess.run([sys.executable, RUN, "--continue", "--out", out, "--tend", "0.16"], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=1500)
        text = p.stdout.decode()
        self.assertEqual(p.returncode, 0, text[-3000:])
        self.assertIn("continuing", text)
        self.assertIn("from t = 0.1 ", text)
        rows = WP.series(out)
        t = [r[0] for r in rows]
        steps = [b - a for a, b in zip(t, t[1:])]
        self.assertAlmostEqual(t[-1], 0.16, places=6)
        self.assertLess(max(steps), 0.0011)        # no gap
        self.assertGreater(min(steps), 0.0009)     # no repeat
        self.assertEqual(len({r[3] for r in rows}), 1, "primaries changed")
        mass = [r[1] for r in rows]
        self.assertTrue(all(b >= a for a, b in zip(mass, mass[1:])), "counted mass went down")
        res = [r[4] for r in rows]
        self.assertTrue(all(b >= a - 1e-15 for a, b in zip(res, res[1:])), "residence records went down")
        # the rows up to the checkpoint are those of the first run
        kept = [r for r in before if r[0] <= 0.1 + 1e-9]
        self.assertEqual(rows[:len(kept)], kept)
        # and the continued rows repeat the first run's after it: the counted mass is the
        # restored count, not counted twice (a primary weighs 6.3e-6 kg)
        again = {round(r[0], 6): r for r in rows}
        for r in before:
            if 0.1 + 1e-9 < r[0] <= 0.12 + 1e-9:
                self.assertLess(abs(again[round(r[0], 6)][1] - r[1]), 1e-6, "counted mass at t = %g" % r[0])
                self.assertEqual(again[round(r[0], 6)][3], r[3])
        # the solver's CPU and clock time over both segments count the steps after 0.1 s of
        # the first segment once: more than the second segment alone, less than both in full
        for clock, first in (("ExecutionTime", cpu1), ("ClockTime", clock1)):
            last = [float(x) for x in re.findall(r"%s = ([\d.e+-]+) s" % clock, open(log).read())][-1]
            total = WP.solver_cpu(log, clock=clock)
            self.assertGreater(total, last, clock)
            self.assertLess(total, first + last + (0.5 if clock == "ClockTime" else 0.0), clock)  # whole seconds
        shutil.rmtree(out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
