#!/usr/bin/env python3
"""Which partner of a bundling pair lies downstream in the Wurster tube: for each snapshot of a
run folder, the same-level nearest neighbours above l = 1 inside the tube between two heights,
and how often the lower atom ID is the upper one.

  validation/wurster_coater/bundle_order.py RUN_DIR [--z0 0.058 --z1 0.09 --ri 0.0095] [--skip 4]

A bundled grain that always takes the lower-ID partner's place (fix mcg/coarsen place
lower_tag) moves the other partner's mass towards it; where the lower ID is mostly the upper
one, mass is moved up the stream. Prints the count, the fraction and the mean height
difference (lower ID minus higher ID). Snapshots: snap.<step>.dump with id x y z radius
f_cgFactor (in.wurster's dump); the first --skip are left out (the pour and the start-up).
"""
import argparse
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from mcgtools.tables import read_dump  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run")
    p.add_argument("--z0", type=float, default=0.058)
    p.add_argument("--z1", type=float, default=0.09)
    p.add_argument("--ri", type=float, default=0.0095, help="inside the tube: r below this")
    p.add_argument("--dp", type=float, default=0.002)
    p.add_argument("--skip", type=int, default=4)
    a = p.parse_args(argv)
    snaps = sorted(glob.glob(os.path.join(a.run, "snap.*.dump")), key=lambda f: int(re.findall(r"(\d+)", f)[-1]))
    above = total = 0
    dz = []
    for f in snaps[a.skip:]:
        cols, rows = read_dump(f)
        it, ix, iy, iz, il = (cols.index(c) for c in ("id", "x", "y", "z", "f_cgFactor"))
        sel = [r for r in rows if math.hypot(r[ix], r[iy]) < a.ri and a.z0 < r[iz] < a.z1 and r[il] > 1.01]
        for r in sel:
            same = [q for q in sel if q is not r and abs(q[il] - r[il]) < 1e-6]
            if not same:
                continue
            q = min(same, key=lambda q: sum((q[k] - r[k]) ** 2 for k in (ix, iy, iz)))
            dist = math.sqrt(sum((q[k] - r[k]) ** 2 for k in (ix, iy, iz)))
            if dist > 4 * r[il] * a.dp or r[it] > q[it]:
                continue  # each pair once, from its lower ID; partners within the search reach
            total += 1
            above += r[iz] > q[iz]
            dz.append(r[iz] - q[iz])
    if not total:
        sys.exit("bundle_order: no pairs above l = 1 in the tube in %d snapshots" % len(snaps[a.skip:]))
    print("%s: %d snapshots, %d same-level nearest pairs above l = 1 in the tube (%g-%g m): lower ID above in %d "
          "(%.0f %%), mean height difference lower ID - higher ID %+.2f mm"
          % (a.run, len(snaps[a.skip:]), total, a.z0, a.z1, above, 100.0 * above / total, 1e3 * sum(dz) / total))


if __name__ == "__main__":
    main()
