#!/usr/bin/env python3
"""Where the resolution went in MCG runs: entities per factor level over time, and the last
snapshot coloured by factor.

  mcg_levels.py RUN_DIR [RUN_DIR ...] --out FIGURE.png [--labels A B ...] [--slice y Y0 Y1]
                                                       [--csv TABLE.csv] [--dt DT]

Each RUN_DIR is a hopper example's output folder: its levels.txt (time, then factor and count
of each level; written by the examples in mcg mode) or, where that is missing, its
snap.<step>.dump files (dump custom with f_cgFactor, the first at the opening; --dt, the time
step, turns their steps into times). Factors between ladder levels (the cbrt(2) intermediates of a coarsening) are
shown as they are. --slice keeps the atoms with Y0 <= y < Y1 in the snapshot panel.
"""
import argparse
import glob
import os
import re
import sys

try:
    from mcgtools.tables import read_dump, read_table
except ImportError:  # scripts/setup makes .venv know scripts/mcgtools
    sys.exit("mcg_levels.py: needs the project's Python helpers: run it with .venv/bin/python or PYTHONPATH=scripts")


def from_levels(path):
    """{factor: [(t, count), ...]} from levels.txt"""
    out = {}
    for row in read_table(path):
        t = row[0]
        for k in range(1, len(row) - 1, 2):
            f, n = round(row[k], 4), row[k + 1]
            if f > 0:
                out.setdefault(f, []).append((t, n))
    return out


def snapshots(run):
    """[(step, path)] of the run's dumps, in step order"""
    snaps = []
    for p in glob.glob(os.path.join(run, "snap.*.dump")):
        m = re.search(r"snap\.(\d+)\.dump$", p)
        if m:
            snaps.append((int(m.group(1)), p))
    return sorted(snaps)


def from_dumps(run, dt):
    """{factor: [(t, count), ...]} from the dumps, the first at the opening; dt: the time step"""
    snaps = snapshots(run)
    if not snaps:
        return {}
    s0 = snaps[0][0]
    out = {}
    for step, p in snaps:
        cols, rows = read_dump(p)
        k = cols.index("f_cgFactor")
        counts = {}
        for r in rows:
            f = round(r[k], 4)
            counts[f] = counts.get(f, 0) + 1
        for f, n in counts.items():
            out.setdefault(f, []).append(((step - s0) * dt, n))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--labels", nargs="*")
    ap.add_argument("--slice", nargs=3, metavar=("AXIS", "LO", "HI"))
    ap.add_argument("--csv", help="also write the counts per factor over time as a table")
    ap.add_argument("--dt", type=float, help="time step [s] of runs that have no levels.txt (their dumps' steps)")
    a = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = a.labels or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    fig, axes = plt.subplots(2, len(a.runs), figsize=(4.2 * len(a.runs), 7.5), squeeze=False)
    table = []
    for c, (run, lab) in enumerate(zip(a.runs, labels)):
        lv = os.path.join(run, "levels.txt")
        if not os.path.exists(lv) and not a.dt:
            sys.exit("mcg_levels.py: %s has no levels.txt: give --dt to read its dumps" % run)
        series = from_levels(lv) if os.path.exists(lv) else from_dumps(run, a.dt)
        ax = axes[0][c]
        for f in sorted(series, reverse=True):
            ts, ns = zip(*series[f])
            ax.plot(ts, ns, "o-" if len(ts) < 20 else "-", ms=3, label="l = %g" % f)
            table += [(lab, t, f, n) for t, n in series[f]]
        ax.set_xlabel("time since opening [s]")
        ax.set_ylabel("entities")
        ax.set_title(lab, fontsize=9)
        ax.legend(fontsize=7)
        snaps = snapshots(run)
        ax = axes[1][c]
        if snaps:
            cols, rows = read_dump(snaps[-1][1])
            ix, iz, ir, il = (cols.index(n) for n in ("x", "z", "radius", "f_cgFactor"))
            if a.slice:
                ia = cols.index(a.slice[0])
                lo, hi = float(a.slice[1]), float(a.slice[2])
                rows = [r for r in rows if lo <= r[ia] < hi]
            xs = [r[ix] for r in rows]
            zs = [r[iz] for r in rows]
            span = max(max(xs) - min(xs), 0.5 * (max(zs) - min(zs)), 1e-12) if rows else 1.0
            ppm = 130.0 / span  # points per metre of a panel about 2 inches wide: markers about to scale
            sc = ax.scatter(xs, zs, s=[(2 * r[ir] * ppm) ** 2 for r in rows],
                            c=[r[il] for r in rows], cmap="viridis", linewidths=0)
            fig.colorbar(sc, ax=ax, label="factor l")
            ax.set_aspect("equal")
            ax.set_xlabel("x [m]")
            ax.set_ylabel("z [m]")
            ax.set_title("last snapshot (step %d)" % snaps[-1][0], fontsize=8)
        else:
            ax.axis("off")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("run,time_since_opening_s,factor,entities\n")
            for lab, t, fac, n in table:
                f.write("%s,%.6g,%g,%d\n" % (lab, t, fac, n))
    print("wrote", a.out)


if __name__ == "__main__":
    main()
