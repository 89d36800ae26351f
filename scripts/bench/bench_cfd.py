#!/usr/bin/env python3
"""DEM-CFD benchmark: time shares of DEM, CFD and coupling on a 10,000-cell, ~9,000-particle
bed (tests/cfd/cases/bench_bed: 2 mm cells, 0.8 mm glass spheres, air at 0.6 m/s), for each
void-fraction model, all in this one invocation (same machine, same build).

  scripts/bench/bench_cfd.py [--steps 40] [--np 1]

Prints, per model: the shares, and the unit costs: CFD time per cell per CFD step, DEM time
per particle per DEM step, coupling time per particle per coupling. The coupling's cell search
walks from each particle's previous cell (seeded); the first coupling uses a tree search.
"""
import argparse
import os
import re
import sys

try:
    from mcgtools import cfdcase as C
    from mcgtools.revision import ROOT
except ImportError:  # scripts/setup makes .venv know scripts/mcgtools
    sys.exit("bench_cfd.py: needs the project's Python helpers: run it with .venv/bin/python (scripts/setup makes it) "
             "or with PYTHONPATH=scripts")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=40, help="CFD steps (10 DEM steps each)")
    ap.add_argument("--np", type=int, default=1)
    a = ap.parse_args()
    print("%-11s %8s %8s %9s %10s %12s %14s %16s" % ("model", "DEM %", "CFD %", "coupl. %", "total s",
                                                   "CFD us/cell", "DEM us/p/step", "coupl. us/p/cpl"))
    for vf in ("centre", "divided", "porousCube"):
        wd = C.prepare(os.path.join(ROOT, "tests", "cfd", "cases", "bench_bed"), {
            "system/controlDict": [(r"^endTime\s+\S+;", "endTime %g;" % (a.steps * 1e-4))],
            "constant/couplingProperties": [(r"voidFractionModel\s+\w+;", "voidFractionModel %s;" % vf)]})
        out = C.run(wd, np=a.np)
        line = [l for l in out.splitlines() if "time shares" in l][-1]
        dem, cfd, cpl = (float(x) for x in re.search(r"DEM (\S+)%, CFD (\S+)%, coupling (\S+)%", line).groups())
        total = float(re.search(r"% of (\S+) s", line).group(1))
        ncpl = int(re.search(r"(\d+) couplings", line).group(1))
        npart = int(re.search(r"(\d+) particles", out).group(1))
        ncell = 10000
        print("%-11s %8.1f %8.1f %9.1f %10.2f %12.2f %14.3f %16.2f" % (
            vf, dem, cfd, cpl, total, 1e6 * total * cfd / 100 / (a.steps * ncell),
            1e6 * total * dem / 100 / (a.steps * 10 * npart), 1e6 * total * cpl / 100 / (ncpl * npart)))


if __name__ == "__main__":
    main()
