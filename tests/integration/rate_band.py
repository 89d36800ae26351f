#!/usr/bin/env python3
"""The reference band of the main example's discharge test (test_examples.RectangularHopper):
the rectangular hopper's MCG 4/2/1 at its small size with the example's defaults, discharged
for 0.06 s, once per filling seed; the steady rate over WINDOW of each seed into
rect_rate_band.csv beside this file, with the command, revision and machine. The test runs the
first seed and holds its rate to the band the seeds give.

    .venv/bin/python tests/integration/rate_band.py [--seeds N]

Run it again when a change of the physics is meant to move the rate (and say so in the commit);
a change that is not meant to must leave the test's rate inside the band.
"""
import argparse
import csv
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
sys.path.insert(0, HERE)

from mcgtools.revision import git_revision, machine  # noqa: E402
from mcgtools.stats import discharge_rate  # noqa: E402

import mcg_harness as H  # noqa: E402
from test_examples import hopper  # noqa: E402

CSV = os.path.join(HERE, "rect_rate_band.csv")
TEND = 0.06
WINDOW = (0.02, 0.06)   # s after opening: past the first flow of the slot's own grains
BLOCKS = 4
# the input's default seed first (the test runs it), then the ladder's and three more primes
# (insert/pack takes primes only)
SEEDS = [32452867, 15485941, 86028157, 49979687, 67867967, 98643263]


def rate_of(out):
    rows = H.read_table(os.path.join(out, "discharge.txt"))
    r, se, t0, t1 = discharge_rate(rows, WINDOW[0], WINDOW[1], BLOCKS)
    return r, se, rows[-1]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=len(SEEDS))
    args = ap.parse_args()
    rows = []
    t0 = time.time()
    for seed in SEEDS[:args.seeds]:
        out, text = hopper("mode", "mcg", "tend", str(TEND), "seed", str(seed))
        if "ERROR" in text:
            with open(os.path.join(out, "stdout.txt"), "w") as f:
                f.write(text)
            sys.exit("seed %d: the run failed: %s/stdout.txt" % (seed, out))
        r, se, last = rate_of(out)
        print("seed %d: %.5f +- %.5f kg/s, %d entities, %d refinements" % (seed, r, se, last[2], last[3]), flush=True)
        rows.append([seed, "%.6g" % r, "%.3g" % se, int(last[2]), int(last[3])])
    with open(CSV, "w", newline="") as f:
        f.write("# command: tests/integration/rate_band.py --seeds %d\n" % args.seeds)
        f.write("# revision %s; %s; %.0f s; rate: kg/s over %g-%g s after opening (%d blocks), "
                "MCG 4/2/1, size small, the example's defaults, tend %g\n" % (
                    git_revision(), machine(), time.time() - t0, WINDOW[0], WINDOW[1], BLOCKS, TEND))
        w = csv.writer(f)
        w.writerow(["seed", "rate_kg_s", "block_se", "entities_end", "refinements_end"])
        w.writerows(rows)
    print("wrote", os.path.relpath(CSV))


if __name__ == "__main__":
    main()
