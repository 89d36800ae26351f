#!/usr/bin/env python3
"""The packing above the slot of the rectangular hopper, from a run's snapshots: solid fraction
and the order the refinement pattern leaves, by height, averaged over the snapshots in a time
window.

  validation/rectangular_hopper/packing.py RUN_DIR [RUN_DIR ...] [--t0 0.1] [--t1 0.3]
        [--zmax 0.04] [--dz 0.0025] [--x0 0 --x1 0.04] [--csv packing.csv] [--png packing.png]

Per height bin (across x0 < x < x1, default the full width; --x0 0.015 --x1 0.025 is the
column above the slot; the whole periodic depth):
- solid fraction: the exact volume of every sphere's part inside the bin (sphere-slab
  intersection), over the bin's volume;
- axis alignment: the share of the contacts between entities of the same factor (centre
  distance below 1.02 of the sum of the radii) whose direction lies within 10 degrees of a
  coordinate axis. A random packing has about 4.6 % (six caps of 10 degrees); a refined
  grain's children sit on a cube (the refinement pattern, orient axes) and touch along the
  axes, so a bed of children that has not rearranged has many more.
The snapshot times come from the step numbers, the step at which the slot opened (the run's
log) and the time step (--dt, the example's 3.2e-6 s for runs down to l = 1). RUN_DIR holds the snap.<step>.dump files of one run (nsnap of the
example sets how many).
"""
import argparse
import glob
import math
import os
import sys

import numpy as np

try:
    from mcgtools import tables
except ImportError:  # scripts/setup makes .venv know scripts/mcgtools
    sys.exit("packing.py: needs the project's Python helpers: run it with .venv/bin/python (scripts/setup makes it) "
             "or with PYTHONPATH=scripts")

W, DEPTH = 0.04, 0.016  # box width [m] and the periodic slab depth of size small


def read_dump(path):
    """{column: numpy array} of a snapshot"""
    cols, rows = tables.read_dump(path)
    a = np.array(rows)
    return {c: a[:, k] for k, c in enumerate(cols)}


def opening_step(run):
    """the step at which the slot opened: the first step of the last run of the log (the
    discharge), under its thermo header"""
    lines = open(os.path.join(run, "log.liggghts"), errors="replace").read().splitlines()
    heads = [k for k, l in enumerate(lines) if l.split()[:1] == ["Step"]]
    if not heads:
        sys.exit("packing: no thermo output in %s/log.liggghts" % run)
    return int(lines[heads[-1] + 1].split()[0])


def cap_volume(r, h):
    """volume of a sphere cap of height h (0 <= h <= 2r)"""
    h = np.clip(h, 0.0, 2 * r)
    return math.pi * h * h * (3 * r - h) / 3.0


def slab_volume(z, r, z0, z1):
    """volume of the spheres (centres z, radii r) between the planes z0 < z1"""
    below_top = cap_volume(r, z1 - (z - r))   # part below z1
    below_bot = cap_volume(r, z0 - (z - r))   # part below z0
    return below_top - below_bot


def aligned_share(x, y, z, r, l, zlo, zhi, x0, x1, cos_tol=math.cos(math.radians(10))):
    """contacts between entities of the same factor, the first with its centre in [zlo, zhi)
    and x0 < x < x1, the second anywhere: (count, aligned count)"""
    m = np.where((z >= zlo) & (z < zhi) & (x > x0) & (x < x1))[0]
    if len(m) < 2:
        return 0, 0
    near = np.where((z >= zlo - 2 * r.max()) & (z < zhi + 2 * r.max()))[0]
    p = np.c_[x[near], y[near], z[near]]
    rr, ll = r[near], l[near]
    tot = al = 0
    for i in m:
        d = p - np.array([x[i], y[i], z[i]])
        d[:, 1] -= DEPTH * np.round(d[:, 1] / DEPTH)
        dist = np.sqrt((d * d).sum(1))
        # each contact once: the partner is later in (z, then index) order
        later = near > i
        j = np.where((dist < 1.02 * (rr + r[i])) & (dist > 0) & (ll == l[i]) & later)[0]
        if len(j) == 0:
            continue
        u = np.abs(d[j]) / dist[j, None]
        tot += len(j)
        al += int((u.max(1) > cos_tol).sum())
    return tot, al


def analyse(run, t0, t1, zmax, dz, dt, x0=0.0, x1=W):
    step0 = opening_step(run)
    snaps = sorted(glob.glob(os.path.join(run, "snap.*.dump")), key=lambda f: int(f.split(".")[-2]))
    use = [f for f in snaps if t0 - 1e-9 <= (int(f.split(".")[-2]) - step0) * dt <= t1 + 1e-9]
    if not use:
        sys.exit("packing: no snapshot of %s lies in %g..%g s after the opening (step %d, dt %g)" % (run, t0, t1, step0, dt))
    edges = np.arange(0.0, zmax + 1e-12, dz)
    nb = len(edges) - 1
    phi = np.zeros(nb)
    cnt = np.zeros(nb)
    ali = np.zeros(nb)
    for f in use:
        a = read_dump(f)
        x, y, z, r = a["x"], a["y"], a["z"], a["radius"]
        l = a.get("f_cgFactor", np.ones_like(r))
        # centres in the band (a sphere cut by the band's sides counts whole: the error is
        # the band's edge effect, small for a band of several diameters)
        inside = (x > x0) & (x < x1)
        for k in range(nb):
            v = slab_volume(z[inside], r[inside], edges[k], edges[k + 1]).sum()
            phi[k] += v / ((x1 - x0) * DEPTH * dz)
            c, al_ = aligned_share(x, y, z, r, l, edges[k], edges[k + 1], x0, x1)
            cnt[k] += c
            ali[k] += al_
    phi /= len(use)
    return edges, phi, np.where(cnt > 0, ali / np.maximum(cnt, 1), np.nan), cnt / len(use), len(use)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+")
    p.add_argument("--t0", type=float, default=0.1)
    p.add_argument("--t1", type=float, default=0.3)
    p.add_argument("--zmax", type=float, default=0.04)
    p.add_argument("--dz", type=float, default=0.0025)
    p.add_argument("--dt", type=float, default=3.2e-6, help="time step of the runs (the example's for l = 1)")
    p.add_argument("--x0", type=float, default=0.0, help="the band across the box [m]")
    p.add_argument("--x1", type=float, default=W)
    p.add_argument("--zones", type=float, nargs="*", default=[0.01, 0.02],
                   help="refinement zone heights to mark on the figure [m] (the example's z2, z1)")
    p.add_argument("--csv")
    p.add_argument("--png")
    a = p.parse_args(argv)
    rows = []
    res = {}
    for run in a.runs:
        name = os.path.basename(os.path.normpath(run))
        edges, phi, al, cnt, ns = analyse(run, a.t0, a.t1, a.zmax, a.dz, a.dt, a.x0, a.x1)
        res[name] = (edges, phi, al)
        print("%s: %d snapshots in %g..%g s" % (name, ns, a.t0, a.t1))
        print("  z [mm]      solid fraction   axis-aligned same-factor contacts (contacts per snapshot)")
        for k in range(len(phi)):
            print("  %5.1f-%5.1f   %.3f            %s" % (1e3 * edges[k], 1e3 * edges[k + 1], phi[k],
                                                     "%.3f (%d)" % (al[k], cnt[k]) if cnt[k] > 0 else "-"))
            rows.append((name, edges[k], edges[k + 1], phi[k], al[k], cnt[k], ns))
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("# command: validation/rectangular_hopper/packing.py %s\n" % " ".join(argv if argv is not None else sys.argv[1:]))
            f.write("run,z0_m,z1_m,solid_fraction,axis_aligned_share,same_factor_contacts_per_snapshot,snapshots\n")
            for r in rows:
                f.write("%s,%g,%g,%.4f,%.4f,%.1f,%d\n" % r)
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(9, 4.5), sharey=True)
        for name, (edges, phi, al) in res.items():
            zc = 0.5e3 * (edges[1:] + edges[:-1])
            ax[0].plot(phi, zc, "o-", label=name)
            ax[1].plot(al, zc, "o-", label=name)
        for zz in a.zones:
            for axx in ax:
                axx.axhline(1e3 * zz, color="grey", lw=0.8, ls="--")
        ax[0].set_xlabel("solid fraction")
        ax[0].set_ylabel("height above the floor [mm]")
        ax[1].set_xlabel("axis-aligned share of the same-factor contacts")
        ax[1].axvline(3 * (1 - math.cos(math.radians(10))), color="grey", ls=":", label="random")
        ax[1].legend(fontsize=7)
        band = "" if (a.x0, a.x1) == (0.0, W) else ", %g < x < %g mm" % (1e3 * a.x0, 1e3 * a.x1)
        fig.suptitle("Rectangular hopper: packing by height%s, %g-%g s (dashed: zone heights)" % (band, a.t0, a.t1))
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
