"""The project's fixes of LIGGGHTS 3.8.0 bugs (scripts/patches/): each is checked on the
behaviour a user met."""
import os
import subprocess
import tempfile
import time
import unittest

import mcg_harness as H
from mcgtools import stl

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


# grains of radii 0.5, 1, 2 and 4 mm poured into a periodic box onto a mesh floor, on 2 ranks
POLYDISPERSE = """atom_style granular
atom_modify map array
boundary p p f
newton off
communicate single vel yes
units si
processors 2 1 1
region domain block 0 0.04 0 0.04 0 0.08 units box
create_box 2 domain
neighbor 0.0003 {style}
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5e6 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.8 0.8 0.8 0.8
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
fix floor all mesh/surface file floor.stl type 2
fix wall all wall/gran model hertz tangential history mesh n_meshes 1 meshes floor
fix grav all gravity 9.81 vector 0 0 -1
fix t1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.0005
fix t2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 radius constant 0.001
fix t3 all particletemplate/sphere 32452843 atom_type 1 density constant 2500 radius constant 0.002
fix t4 all particletemplate/sphere 32452867 atom_type 1 density constant 2500 radius constant 0.004
fix pdd all particledistribution/discrete 49979687 4 t1 0.85 t2 0.1 t3 0.04 t4 0.01
region fill block 0 0.04 0 0.04 0.005 0.075 units box
fix ins all insert/pack seed 67867967 distributiontemplate pdd insert_every once overlapcheck yes &
    volumefraction_region 0.25 region fill
fix integr all nve/sphere
compute rke all erotate/sphere
thermo_style custom step atoms ke c_rke
thermo 1000
run 3000
print "MCG state $(ke) $(c_rke) $(xcm(all,z))"
"""


class NeighborMulti(unittest.TestCase):
    def test_multi_builds_the_bin_list(self):
        """0006-granular-neighbor-multi.patch. Break caught: 'neighbor ... multi' with a
        granular pair style built empty lists (LIGGGHTS-PUBLIC's empty build): the grains fell
        through one another without an error. The size-class list (radii 0.5 to 4 mm, mesh
        floor, 2 ranks) must hold the pairs of style bin at every build and give the bin run's
        state after 3000 steps of contacts."""
        floor = stl.stl_text(stl.rect(0.0, 0.04, 0.0, 0.04, 0.0), "floor")
        outs = {}
        for style in ("bin", "multi"):
            _, out = H.run(POLYDISPERSE.format(style=style), nprocs=2, files={"floor.stl": floor}, timeout=600)
            outs[style] = out
        counts = {s: [int(l.split()[-1]) for l in o.splitlines() if l.startswith("Total # of neighbors")]
                  for s, o in outs.items()}
        self.assertEqual(counts["multi"], counts["bin"])
        self.assertGreater(counts["bin"][-1], 1000)
        bin_state, multi_state = H.marked(outs["bin"], "state"), H.marked(outs["multi"], "state")
        for a, b in zip(bin_state, multi_state):
            self.assertAlmostEqual(a, b, delta=1e-6 * abs(a) + 1e-12)

    def test_include_group_is_refused(self):
        """neigh_modify include has no size-class build: an error naming it, not a silent list"""
        script = POLYDISPERSE.format(style="multi").replace("processors 2 1 1\n", "").replace(
            "neigh_modify delay 0", "neigh_modify delay 0\ngroup g type 1\natom_modify first g\nneigh_modify include g")
        floor = stl.stl_text(stl.rect(0.0, 0.04, 0.0, 0.04, 0.0), "floor")
        _, out = H.run(script, files={"floor.stl": floor}, expect_fail=True, timeout=300)
        self.assertIn("neighbor multi with a granular pair style: neigh_modify include is not supported", out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
