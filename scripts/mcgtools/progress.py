"""Run a LIGGGHTS or mcgDEMFoam command, stream its output to a log file as it runs, and
report progress: which run, simulated time (or steps) against the total, speed, time left.

Stdlib only. On a terminal one status line is redrawn in place; otherwise (a log, nohup) a
line is printed every `every` seconds.

LIGGGHTS: the command should echo its input (`-echo screen`): the planned length of each
`run N` is read from the echo, the current step from the thermo rows.
mcgDEMFoam: `Time = t` lines against the endTime passed as `total`.
"""
import re
import shutil
import subprocess
import sys
import time

_RUN = re.compile(r"^run\s+(\d+)")
_ROW = re.compile(r"^\s*(\d+)\s+[-+0-9.eE]+")
_FOAM = re.compile(r"^Time = ([0-9.eE+-]+)")


def _fmt(s):
    s = int(max(0, s))
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60)


class Progress:
    def __init__(self, label, total=None, every=30.0, stream=sys.stdout):
        self.label, self.total, self.every, self.stream = label, total, every, stream
        self.tty = stream.isatty()
        self.t0 = self.t_last = time.time()
        self.nrun, self.run_len, self.run_start, self.step, self.step0, self.t_step0 = 0, None, None, None, None, None
        self.sim = None

    def line(self, text):
        m = _RUN.match(text)
        if m:  # a new LIGGGHTS run: its planned length
            self.nrun += 1
            self.run_len, self.run_start, self.step0, self.t_step0 = int(m.group(1)), None, None, None
            return
        m = _FOAM.match(text)
        if m:
            self.sim = float(m.group(1))
            if self.step0 is None:
                self.step0, self.t_step0 = self.sim, time.time()
            self.maybe_report()
            return
        m = _ROW.match(text)
        if m and self.run_len is not None:
            step = int(m.group(1))
            if self.run_start is None:
                self.run_start = step
            self.step = step
            if self.step0 is None:
                self.step0, self.t_step0 = step, time.time()
            self.maybe_report()

    def status(self):
        now = time.time()
        el = now - self.t0
        if self.sim is not None and self.total:  # mcgDEMFoam: fluid time
            rate = (self.sim - self.step0) / max(now - self.t_step0, 1e-9)
            left = (self.total - self.sim) / rate if rate > 0 else float("nan")
            frac = self.sim / self.total
            return "%s: t = %.4g of %.4g s (%3.0f%%), %.3g s/h simulated, elapsed %s, left ~%s" % (
                self.label, self.sim, self.total, 100 * frac, 3600 * rate, _fmt(el), _fmt(left) if left == left else "?")
        if self.step is not None and self.run_len:
            done = self.step - self.run_start
            rate = (self.step - self.step0) / max(now - self.t_step0, 1e-9)
            left = (self.run_len - done) / rate if rate > 0 else float("nan")
            return "%s: run %d, step %d of %d (%3.0f%%), %.0f steps/s, elapsed %s, this run's time left ~%s" % (
                self.label, self.nrun, done, self.run_len, 100.0 * done / self.run_len, rate, _fmt(el),
                _fmt(left) if left == left else "?")
        return "%s: starting (elapsed %s)" % (self.label, _fmt(el))

    def maybe_report(self, force=False):
        now = time.time()
        if not force and not self.tty and now - self.t_last < self.every:
            return
        if self.tty and not force and now - self.t_last < 1.0:
            return
        self.t_last = now
        s = self.status()
        if self.tty:
            self.stream.write("\r" + s[:160].ljust(160))
        else:
            self.stream.write(s + "\n")
        self.stream.flush()

    def done(self, rc):
        if self.tty:
            self.stream.write("\n")
        self.stream.write("%s: finished (rc %d) after %s\n" % (self.label, rc, _fmt(time.time() - self.t0)))
        self.stream.flush()


def line_buffered(cmd):
    """cmd with its standard output and error line-buffered (coreutils' stdbuf) where stdbuf
    exists: LIGGGHTS writes its screen output through stdio, which holds it back in blocks of
    4 kB when it goes to a pipe, so that the progress would see nothing for minutes"""
    sb = shutil.which("stdbuf")
    return [sb, "-oL", "-eL"] + list(cmd) if sb else list(cmd)


def run(cmd, cwd, log_path, label, total=None, env=None, append=False, every=30.0):
    """run cmd in cwd; its stdout and stderr go to log_path line by line; returns (rc, wall s)"""
    prog = Progress(label, total=total, every=every)
    t0 = time.time()
    with open(log_path, "a" if append else "w") as log:
        p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             bufsize=1, universal_newlines=True, errors="replace")
        for text in p.stdout:
            log.write(text)
            log.flush()
            prog.line(text)
        rc = p.wait()
    prog.done(rc)
    return rc, time.time() - t0


if __name__ == "__main__":  # a self-check on a fake LIGGGHTS output
    import io
    out = io.StringIO()
    pr = Progress("demo", stream=out, every=0.0)
    for t in ["run 100", "Step Atoms", "0 10 0.1", "50 10 0.1", "100 10 0.1"]:
        pr.line(t)
    assert "step 100 of 100" in out.getvalue(), out.getvalue()
    print("ok")
