"""Running mcgDEMFoam on a case folder: copy it, edit it, mesh it, run it.

    from mcgtools import cfdcase
    wd = cfdcase.prepare("tests/cfd/cases/bench_bed", {"system/controlDict": [(pattern, text)]})
    out = cfdcase.run(wd, np=2)

The solver is $MCG_DEMFOAM or build/mcgDEMFoam of this checkout; blockMesh and decomposePar
are OpenFOAM's (WM_PROJECT_DIR defaults to Debian's /usr/share/openfoam).
"""
import os
import re
import shutil
import subprocess
import tempfile

from .mpi import mpi_launcher, shared_machine_env
from .revision import ROOT


def solver():
    b = os.environ.get("MCG_DEMFOAM", os.path.join(ROOT, "build", "mcgDEMFoam"))
    if not os.access(b, os.X_OK):
        raise RuntimeError("mcgDEMFoam not found at %s (scripts/setup --cfd, then scripts/build)" % b)
    return b


def env():
    e = shared_machine_env()
    e.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return e


def prepare(case_dir, edits=None):
    """copy the case folder case_dir to a fresh temporary folder, apply the edits ({file
    relative to the case: [(regular expression, replacement)]}; one that matches nothing is
    an error) and run blockMesh there; returns the folder"""
    wd = tempfile.mkdtemp(prefix="mcgcfd-%s-" % os.path.basename(os.path.normpath(case_dir)))
    shutil.rmtree(wd)
    shutil.copytree(case_dir, wd)
    for rel, subs in (edits or {}).items():
        path = os.path.join(wd, rel)
        text = open(path).read()
        for pat, rep in subs:
            text, n = re.subn(pat, rep, text, flags=re.M)
            if n == 0:
                raise ValueError("edit %r matched nothing in %s" % (pat, rel))
        open(path, "w").write(text)
    p = subprocess.run(["blockMesh"], cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env())
    if p.returncode != 0:
        raise RuntimeError("blockMesh failed in %s:\n%s" % (wd, p.stdout.decode()[-3000:]))
    return wd


def run(wd, np=1, timeout=1200, expect_fail=False):
    cmd = [solver()]
    if np > 1:
        p = subprocess.run(["decomposePar", "-force"], cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env())
        if p.returncode != 0:
            raise RuntimeError("decomposePar failed:\n%s" % p.stdout.decode()[-3000:])
        cmd = mpi_launcher(np, oversubscribe=True) + cmd + ["-parallel"]
    p = subprocess.run(["stdbuf", "-o0", "-e0"] + cmd, cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       env=env(), timeout=timeout)
    out = p.stdout.decode(errors="replace")
    open(os.path.join(wd, "log.mcgDEMFoam"), "w").write(out)
    failed = p.returncode != 0 or "FOAM FATAL" in out or "ERROR" in out
    if failed and not expect_fail:
        raise RuntimeError("mcgDEMFoam failed (rc %d) in %s:\n%s" % (p.returncode, wd, out[-4000:]))
    if expect_fail and not failed:
        raise RuntimeError("mcgDEMFoam was expected to fail in %s" % wd)
    return out
