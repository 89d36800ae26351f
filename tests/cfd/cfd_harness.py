"""Run mcgDEMFoam on the test cases in tests/cfd/cases and read back numbers (stdlib only).

A case is copied to a fresh temporary folder, edited (dictionary entries replaced by regular
expressions), meshed with Debian's blockMesh and run with build/mcgDEMFoam (or $MCG_DEMFOAM).
"""
import os
import re
import shutil
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def _load_launcher():
    """scripts/mcgtools/mpi.py, the project's one MPI launcher (MCG_MPIRUN), loaded by path"""
    import importlib.util
    spec = importlib.util.spec_from_file_location("mcgtools_mpi", os.path.join(ROOT, "scripts", "mcgtools", "mpi.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


_mpi = _load_launcher()
mpi_launcher, shared_machine_env = _mpi.mpi_launcher, _mpi.shared_machine_env
CASES = os.path.join(HERE, "cases")


def solver():
    b = os.environ.get("MCG_DEMFOAM", os.path.join(ROOT, "build", "mcgDEMFoam"))
    if not os.access(b, os.X_OK):
        raise RuntimeError("mcgDEMFoam not found at %s (scripts/setup --cfd, then scripts/build)" % b)
    return b


def env():
    e = shared_machine_env()
    e.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return e


def prepare(case, edits=None):
    """copy tests/cfd/cases/<case> to a temporary folder; edits: {relative file: [(pattern, replacement)]}"""
    wd = tempfile.mkdtemp(prefix="mcgcfd-%s-" % case)
    shutil.rmtree(wd)
    shutil.copytree(os.path.join(CASES, case), wd)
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
