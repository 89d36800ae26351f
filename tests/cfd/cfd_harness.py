"""Run mcgDEMFoam on the test cases in tests/cfd/cases and read back numbers (stdlib only).

A case is copied to a fresh temporary folder, edited (dictionary entries replaced by regular
expressions), meshed with Debian's blockMesh and run with build/mcgDEMFoam (or $MCG_DEMFOAM):
mcgtools.cfdcase, with scripts/ on PYTHONPATH (CTest sets it).
"""
import os
import re

from mcgtools import cfdcase
from mcgtools.cfdcase import run  # noqa: F401
from mcgtools.revision import ROOT  # noqa: F401

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.join(HERE, "cases")


def prepare(case, edits=None):
    """tests/cfd/cases/<case> copied, edited and meshed (mcgtools.cfdcase.prepare)"""
    return cfdcase.prepare(os.path.join(CASES, case), edits)


def read_internal_field(path):
    """values of an ASCII internalField (scalar: floats; vector: tuples)"""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if not m:
        m2 = re.search(r"internalField\s+uniform\s+([^;]+);", text)
        raise ValueError("uniform field %s: %s" % (path, m2.group(1) if m2 else "?"))
    kind, n = m.group(1), int(m.group(2))
    body = text[m.end():]
    if kind == "scalar":
        vals = [float(x) for x in body.split(")")[0].split()[:n]]
    else:
        vals = [tuple(float(y) for y in t.split()) for t in re.findall(r"\(([^()]*)\)", body)[:n]]
    return vals


def last_time(wd):
    times = []
    for d in os.listdir(wd):
        try:
            times.append((float(d), d))
        except ValueError:
            pass
    return max(times)[1]


def coupling_report(out):
    """the last 'mcg coupling (run)' / 'mcg coupling:' time-share line, parsed"""
    lines = [l for l in out.splitlines() if l.startswith("mcg coupling") and "time shares" in l]
    if not lines:
        raise ValueError("no coupling report in the output")
    l = lines[-1]
    vec = lambda tag: tuple(float(x) for x in re.search(tag + r" \(([^)]*)\)", l).group(1).split())
    m = re.search(r"solid volume (\S+) of (\S+) m\^3", l)
    shares = re.search(r"DEM (\S+)%, CFD (\S+)%, coupling (\S+)%", l)
    return dict(drag=vec("particle drag"), source=vec("fluid source"), solid=float(m.group(1)),
                particles=float(m.group(2)), shares=tuple(float(x) for x in shares.groups()))
