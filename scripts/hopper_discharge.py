#!/usr/bin/env python3
"""Discharge rate of a hopper run from its discharge.txt (time, mass through the outlet, ...).

  hopper_discharge.py FILE [--t0 T0] [--t1 T1] [--blocks B]

The rate is the least-squares slope of mass against time over the steady window [t0, t1]
(default: from a third of the run to its end). Its uncertainty comes from block averaging:
the window is cut into B blocks (default 5), the rate of each block taken, and the standard
error of their mean reported. Prints 'rate_kg_s stderr_kg_s t0 t1 blocks'.
"""
import argparse
import math
import sys


def read(path):
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        try:
            rows.append([float(x) for x in line.split()])
        except ValueError:
            pass
    return rows


def slope(t, m):
    n = len(t)
    if n < 2:
        return float("nan")
    tm, mm = sum(t) / n, sum(m) / n
    den = sum((x - tm) ** 2 for x in t)
    return sum((x - tm) * (y - mm) for x, y in zip(t, m)) / den if den > 0 else float("nan")


def rate(rows, t0=None, t1=None, blocks=5):
    t = [r[0] for r in rows]
    m = [r[1] for r in rows]
    if not t:
        raise ValueError("no data")
    t0 = t[-1] / 3.0 if t0 is None else t0
    t1 = t[-1] if t1 is None else t1
    sel = [(a, b) for a, b in zip(t, m) if t0 <= a <= t1]
    if len(sel) < 2 * blocks:
        raise ValueError("too few samples in [%g, %g] for %d blocks" % (t0, t1, blocks))
    r = slope([a for a, _ in sel], [b for _, b in sel])
    per = len(sel) // blocks
    rb = []
    for k in range(blocks):
        chunk = sel[k * per:(k + 1) * per]
        rb.append((chunk[-1][1] - chunk[0][1]) / (chunk[-1][0] - chunk[0][0]))
    mean = sum(rb) / blocks
    se = math.sqrt(sum((x - mean) ** 2 for x in rb) / (blocks - 1) / blocks)
    return r, se, t0, t1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--t0", type=float)
    ap.add_argument("--t1", type=float)
    ap.add_argument("--blocks", type=int, default=5)
    a = ap.parse_args()
    try:
        r, se, t0, t1 = rate(read(a.file), a.t0, a.t1, a.blocks)
    except ValueError as e:
        sys.exit("hopper_discharge: %s: %s" % (a.file, e))
    print("%.6g %.3g %.4g %.4g %d" % (r, se, t0, t1, a.blocks))


if __name__ == "__main__":
    main()
