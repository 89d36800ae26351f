"""Run the project's LIGGGHTS build on generated input scripts and read back numbers.

Stdlib only, so that the tests run with the system python3. The binary is taken from
$LIGGGHTS_BIN (CTest sets it) or build/liggghts.
"""
import math
import os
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


def binary():
    b = os.environ.get("LIGGGHTS_BIN", os.path.join(ROOT, "build", "liggghts"))
    if not os.access(b, os.X_OK):
        raise RuntimeError("LIGGGHTS binary not found at %s (build first, or set LIGGGHTS_BIN)" % b)
    return b


class RunError(RuntimeError):
    def __init__(self, msg, output):
        RuntimeError.__init__(self, msg)
        self.output = output


def run(script, nprocs=1, workdir=None, files=None, timeout=900, expect_fail=False):
    """Run `script` (input text) in `workdir` (a fresh temporary folder by default).
    `files` maps file names to contents written beside it. Returns (workdir, output)."""
    wd = workdir or tempfile.mkdtemp(prefix="mcgtest-")
    for name, text in (files or {}).items():
        with open(os.path.join(wd, name), "w") as f:
            f.write(text)
    with open(os.path.join(wd, "in.test"), "w") as f:
        f.write(script)
    # unbuffered: LIGGGHTS' error->one() aborts without flushing the screen
    cmd = ["stdbuf", "-o0", "-e0", binary(), "-in", "in.test", "-log", "log.liggghts", "-echo", "none"]
    if nprocs > 1:
        cmd = mpi_launcher(nprocs, oversubscribe=True) + cmd
    env = shared_machine_env()
    p = subprocess.run(cmd, cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=timeout, env=env)
    out = p.stdout.decode(errors="replace")
    failed = p.returncode != 0 or "ERROR" in out
    if failed and not expect_fail:
        raise RunError("liggghts failed (rc %d) in %s:\n%s" % (p.returncode, wd, out[-4000:]), out)
    if expect_fail and not failed:
        raise RunError("liggghts was expected to fail but did not (%s)" % wd, out)
    return wd, out


def read_table(path):
    """rows of floats from a file written by fix print (lines starting with # skipped)"""
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            try:
                rows.append([float(x) for x in s.split()])
            except ValueError:
                continue
    return rows


def marked(output, key):
    """values printed by the input as 'MCG key v1 v2 ...' (last occurrence)"""
    val = None
    for line in output.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0] == "MCG" and parts[1] == key:
            val = [float(x) for x in parts[2:]]
    if val is None:
        raise KeyError("no 'MCG %s' line in the output" % key)
    return val


def crossings(t, y):
    """times where y changes sign (linear interpolation)"""
    out = []
    for k in range(1, len(y)):
        if (y[k - 1] <= 0.0 < y[k]) or (y[k - 1] > 0.0 >= y[k]):
            out.append(t[k - 1] + (t[k] - t[k - 1]) * (0.0 - y[k - 1]) / (y[k] - y[k - 1]))
    return out


def stl_square(axis_value, half, normal="x"):
    """ASCII STL of a square in the plane x = axis_value (two triangles)"""
    a, h = axis_value, half
    if normal != "x":
        raise ValueError("only x-normal squares are needed")
    p = [(a, -h, -h), (a, h, -h), (a, h, h), (a, -h, h)]
    tris = [(p[0], p[1], p[2]), (p[0], p[2], p[3])]
    lines = ["solid square"]
    for t in tris:
        lines.append("facet normal 1 0 0")
        lines.append(" outer loop")
        for v in t:
            lines.append("  vertex %.9g %.9g %.9g" % v)
        lines.append(" endloop")
        lines.append("endfacet")
    lines.append("endsolid square")
    return "\n".join(lines) + "\n"


# --- the linear spring-dashpot predictions, written out independently of the plugin ---

def zeta(e):
    le = math.log(e)
    return -le / math.sqrt(math.pi ** 2 + le ** 2)


def t_collision(kn, meff, e):
    return math.pi / (math.sqrt(kn / meff) * math.sqrt(1.0 - zeta(e) ** 2))


def delta_max(kn, meff, e, v):
    w0 = math.sqrt(kn / meff)
    z = zeta(e)
    wd = w0 * math.sqrt(1.0 - z * z)
    tp = math.atan2(math.sqrt(1.0 - z * z), z) / wd
    return v / wd * math.exp(-z * w0 * tp) * math.sin(wd * tp)


def scaled(law, l, kn, kt, e, mu):
    """same-factor parameter set (kn, kt, e, mu) of the paper's laws"""
    n = l ** 3
    if law == "l2":
        return l * kn, l * kt, e, mu
    if law == "l3":
        return n * kn, n * kt, e, mu
    if law in ("sds", "sds-fric"):
        return n * kn, n * kt, e ** math.sqrt(n), (mu / math.sqrt(l) if law == "sds-fric" else mu)
    if law == "off":
        return kn, kt, e, mu
    raise ValueError(law)
