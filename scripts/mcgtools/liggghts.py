"""Running the project's LIGGGHTS build on an input given as text, in a folder of its own.

    from mcgtools import liggghts
    wd, out = liggghts.run(script, nprocs=2, files={"floor.stl": text})

The binary is $LIGGGHTS_BIN or build/liggghts of this checkout.
"""
import os
import subprocess
import tempfile

from .mpi import mpi_launcher, shared_machine_env
from .revision import ROOT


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
