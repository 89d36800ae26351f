"""The git revision and the machine a result was made with."""
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def machine():
    """CPU model and core count of this machine, for the record"""
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s, %d cores" % (model, os.cpu_count() or 0)


def git_revision(root=ROOT, mark_uncommitted=True):
    """the short hash of HEAD, '+uncommitted' appended when tracked files differ from it
    (mark_uncommitted); '?' outside a git checkout or without git"""
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, universal_newlines=True).stdout.strip()
        if not rev:
            return "?"
        if mark_uncommitted:
            dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                                   stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                   universal_newlines=True).stdout.strip()
            rev += "+uncommitted" if dirty else ""
        return rev
    except OSError:
        return "?"
