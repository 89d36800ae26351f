#!/usr/bin/env python3
"""The fuzz test's long setting: runs many scenes of tests/integration/test_fuzz.py (the same
generator and checks) and prints a summary: scenes run and passed, per kind.

    scripts/bench/fuzz.py [--seed S] [--scenes N] [--first K] [--keep]

Scene k of seed S is the same scene here and in the test (MCG_FUZZ_SEED=S MCG_FUZZ_ONLY=k).
The binary is $LIGGGHTS_BIN or build/liggghts. Exit status 1 when a scene failed. This runs
`test_fuzz.py --long ARGS` in tests/integration, where the test's modules are.
"""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

if __name__ == "__main__":
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([os.path.join(ROOT, "scripts")] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    here = os.path.join(ROOT, "tests", "integration")
    sys.exit(subprocess.call([sys.executable, "test_fuzz.py", "--long"] + sys.argv[1:], cwd=here, env=env))
