#!/usr/bin/env python3
"""Discharge rate of a hopper run from its discharge.txt (time, mass through the outlet, ...).

  hopper_discharge.py FILE [--t0 T0] [--t1 T1] [--blocks B]

The rate is the least-squares slope of mass against time over the steady window [t0, t1]
(default: from a third of the run to its end). Its uncertainty comes from block averaging:
the window is cut into B blocks (default 5), the rate of each block taken, and the standard
error of their mean reported. Prints 'rate_kg_s stderr_kg_s t0 t1 blocks'.
"""
import argparse
import sys

from mcgtools.stats import discharge_rate
from mcgtools.tables import read_table


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--t0", type=float)
    ap.add_argument("--t1", type=float)
    ap.add_argument("--blocks", type=int, default=5)
    a = ap.parse_args()
    try:
        r, se, t0, t1 = discharge_rate(read_table(a.file), a.t0, a.t1, a.blocks)
    except ValueError as e:
        sys.exit("hopper_discharge: %s: %s" % (a.file, e))
    print("%.6g %.3g %.4g %.4g %d" % (r, se, t0, t1, a.blocks))


if __name__ == "__main__":
    main()
