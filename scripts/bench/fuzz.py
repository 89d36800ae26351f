#!/usr/bin/env python3
"""The fuzz test's long setting: runs many scenes of tests/integration/test_fuzz.py (the same
generator and checks) and prints a summary: scenes run and passed, per kind.

    scripts/bench/fuzz.py [--seed S] [--scenes N] [--first K] [--keep]

Scene k of seed S is the same scene here and in the test (MCG_FUZZ_SEED=S MCG_FUZZ_ONLY=k).
The binary is $LIGGGHTS_BIN or build/liggghts. Exit status 1 when a scene failed.
"""
import argparse
import collections
import os
import platform
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tests", "integration"))
import test_fuzz as F  # noqa: E402


def cpu():
    model, cores = platform.processor() or "?", os.cpu_count()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s, %s cores" % (model, cores)


def revision():
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, universal_newlines=True).stdout.strip() or "?"
    except OSError:
        return "?"


def happened(stats):
    """what the zones did in the scene"""
    out = []
    if stats.get("nref", 0) > 0:
        out.append("happened: refinement")
    if stats.get("ncoa", 0) > 0:
        out.append("happened: coarsening")
    if stats.get("shrunk", 0) > 0:
        out.append("happened: still growing at the end")
    if stats.get("dmom") is not None:
        out.append("happened: momentum checked")
    if stats.get("vmax", 0.0) > F.V_SANE:
        out.append("happened: speeds above %g m/s" % F.V_SANE)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=F.DEFAULT_SEED)
    ap.add_argument("--scenes", type=int, default=200)
    ap.add_argument("--first", type=int, default=0, help="index of the first scene")
    ap.add_argument("--keep", action="store_true", help="keep every scene's folder")
    a = ap.parse_args()

    print("fuzz: seed %d, scenes %d..%d, revision %s, %s" % (
        a.seed, a.first, a.first + a.scenes - 1, revision(), cpu()))
    sys.stdout.flush()
    per_kind = collections.OrderedDict()
    failed, t0, slowest = [], time.time(), (0.0, None)
    for k in range(a.first, a.first + a.scenes):
        p, fail, stats, dt = F.run_scene(a.seed, k, a.keep)
        slowest = max(slowest, (dt, k))
        ok = not fail
        print("scene %d: %s %.1f s  %s" % (k, "ok  " if ok else "FAIL", dt, F.brief(stats)))
        if not ok:
            failed.append((k, p, fail, stats.get("folder")))
            for line in fail:
                print("    " + line.replace("\n", "\n    "))
        sys.stdout.flush()
        for kind in F.kinds(p) + happened(stats):
            run, passed = per_kind.get(kind, (0, 0))
            per_kind[kind] = (run + 1, passed + ok)
    wall = time.time() - t0
    n = a.scenes
    print("\nsummary: %d scenes run, %d passed, %d failed, wall %.0f s (mean %.2f s, slowest %.1f s: scene %d)"
          % (n, n - len(failed), len(failed), wall, wall / max(n, 1), slowest[0], slowest[1]))
    # per kind, grouped: value run/passed
    groups = collections.OrderedDict()
    for kind in sorted(per_kind):
        g, v = kind.split(": ", 1)
        groups.setdefault(g, []).append("%s %d/%d" % (v, per_kind[kind][0], per_kind[kind][1]))
    print("\n| kind | scenes run/passed |\n|---|---|")
    for g, vs in groups.items():
        print("| %s | %s |" % (g, ", ".join(vs)))
    for k, p, fail, folder in failed:
        print("\nscene %d of seed %d FAILED (folder %s): %s\n  reproduce: cd tests/integration && MCG_FUZZ_SEED=%d "
              "MCG_FUZZ_ONLY=%d MCG_FUZZ_KEEP=1 python3 -m unittest -v test_fuzz\n  %s"
              % (k, a.seed, folder, F.describe(p), a.seed, k, "\n  ".join(fail)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
