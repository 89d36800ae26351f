#!/usr/bin/env python3
"""Rectangular-hopper validation ladder (Brandt et al. 2024, section 5.1) at the reduced size.

  validation/rectangular_hopper/run_ladder.py [--tend 0.3] [--np 1] [--only NAME ...] [--plot-only]

Runs no CG, CG l=2, CG l=4 and MCG 4/2/1 one after the other with the same binary, rank
count and machine (the timings are comparable), then writes results.csv and the figures
discharge.png, deviation.png, cost.png, snapshots.png here. Run outputs go to runs/ (not
committed). The exact command, git revision and wall time go to results.csv's header.
"""
import argparse
import csv
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
EX = os.path.join(ROOT, "examples", "rectangular_hopper")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import hopper_discharge as HD  # noqa: E402

VARIANTS = [  # name, label, liggghts variables, paper delta
    ("nocg", "no CG", dict(mode="nocg"), 0.0),
    ("cg2", "CG l=2", dict(mode="cg", l="2"), -0.259),
    ("cg4", "CG l=4", dict(mode="cg", l="4"), -0.594),
    ("mcg421", "MCG 4/2/1", dict(mode="mcg", l="4", z1="0.02", z2="0.01"), -0.018),
]


def run_one(name, var, args):
    out = os.path.join(HERE, "runs", name)
    os.makedirs(out, exist_ok=True)
    cmd = [args.bin, "-in", "in.rectangular_hopper", "-echo", "none", "-log", os.path.join(out, "log.liggghts"),
           "-var", "out", out, "-var", "tend", str(args.tend), "-var", "size", "small"]
    for k, v in var.items():
        cmd += ["-var", k, v]
    if args.np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "-np", str(args.np)] + cmd
    t0 = time.time()
    p = subprocess.run(cmd, cwd=EX, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    wall = time.time() - t0
    open(os.path.join(out, "stdout.txt"), "wb").write(p.stdout)
    if p.returncode != 0:
        sys.exit("run %s failed:\n%s" % (name, p.stdout.decode()[-3000:]))
    with open(os.path.join(out, "wall_s"), "w") as f:
        f.write("%.2f\n" % wall)
    with open(os.path.join(out, "revision"), "w") as f:
        f.write(git_revision() + "\n")
    print("%-8s %.1f s" % (name, wall), flush=True)


def loop_time(log):
    t = 0.0
    for line in open(log):
        if line.startswith("Loop time of"):
            t += float(line.split()[3])
    return t


def represented0(log):
    """primary particles represented at the opening (after trimming to the fill height)"""
    for line in open(log):
        if line.startswith("MCG opening with"):
            return float(line.split()[3])
    return float("nan")


def collect(args):
    rows = []
    for name, label, var, paper in VARIANTS:
        out = os.path.join(HERE, "runs", name)
        d = HD.read(os.path.join(out, "discharge.txt"))
        r, se, t0, t1 = HD.rate(d, args.t0, None, 5)
        ents = [x[2] for x in d if x[0] >= t0]
        log = os.path.join(out, "log.liggghts")
        lmin = {"nocg": 1.0, "cg": float(var.get("l", 1)), "mcg": float(var.get("l", 4)) / 4}[var["mode"]]
        rows.append(dict(name=name, label=label, rate=r, se=se, t0=t0, t1=t1, rep0=represented0(log),
                         entities_mean=sum(ents) / len(ents), dt=3.2e-6 * lmin, loop_s=loop_time(log),
                         wall_s=float(open(os.path.join(out, "wall_s")).read()), paper_delta=paper, data=d))
    ref = rows[0]
    for x in rows:
        x["delta"] = (x["rate"] - ref["rate"]) / ref["rate"]
        x["delta_se"] = abs(x["rate"] / ref["rate"]) * ((x["se"] / x["rate"]) ** 2 + (ref["se"] / ref["rate"]) ** 2) ** 0.5 if x is not ref else 0.0
        x["t_norm"] = x["loop_s"] / ref["loop_s"]
        x["n_norm"] = x["entities_mean"] / ref["entities_mean"]
        x["dt_ratio"] = ref["dt"] / x["dt"]
    return rows


def git_revision():
    rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, stdout=subprocess.PIPE).stdout.decode().strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                           stdout=subprocess.PIPE).stdout.decode().strip()
    return rev + ("+uncommitted" if dirty else "")


def write_csv(rows, args):
    revs = set()
    for x in rows:
        f = os.path.join(HERE, "runs", x["name"], "revision")
        revs.add(open(f).read().strip() if os.path.exists(f) else "unknown")
    rev = ", ".join(sorted(revs))
    total_wall = sum(x["wall_s"] for x in rows)
    path = os.path.join(HERE, "results.csv")
    with open(path, "w", newline="") as f:
        f.write("# command: %s\n" % " ".join(["validation/rectangular_hopper/run_ladder.py"] + sys.argv[1:]))
        f.write("# git revision of the runs: %s; ladder wall time %.0f s (sum of the runs); %d rank(s); "
                "size small (12 mm slab, 60 mm fill); 1 core of a 2-core machine\n" % (rev, total_wall, args.np))
        w = csv.writer(f)
        w.writerow(["variant", "rate_kg_s", "rate_stderr_kg_s", "delta", "delta_stderr", "paper_delta",
                    "window_t0_s", "window_t1_s", "primary_particles_at_opening", "mean_entities", "dt_s", "loop_time_s", "t_norm",
                    "entities_norm", "dt_ratio"])
        for x in rows:
            w.writerow([x["label"], "%.5g" % x["rate"], "%.2g" % x["se"], "%.4f" % x["delta"], "%.4f" % x["delta_se"],
                        x["paper_delta"], "%.3g" % x["t0"], "%.3g" % x["t1"], "%.0f" % x["rep0"], "%.0f" % x["entities_mean"],
                        "%.3g" % x["dt"], "%.1f" % x["loop_s"], "%.4f" % x["t_norm"], "%.4f" % x["n_norm"],
                        "%.3g" % x["dt_ratio"]])
    print(open(path).read())


def plots(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for x in rows:
        ax.plot([r[0] for r in x["data"]], [1e3 * r[1] for r in x["data"]], label=x["label"])
    ax.set_xlabel("time after opening [s]")
    ax.set_ylabel("discharged mass [g]")
    ax.set_title("Rectangular hopper (reduced slab): discharge")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "discharge.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    xs = range(1, len(rows))
    ax.bar([i - 0.2 for i in xs], [rows[i]["delta"] for i in xs], 0.4, yerr=[rows[i]["delta_se"] for i in xs],
           label="this work (reduced)", capsize=3)
    ax.bar([i + 0.2 for i in xs], [rows[i]["paper_delta"] for i in xs], 0.4, label="Brandt et al. 2024")
    ax.set_xticks(list(xs))
    ax.set_xticklabels([rows[i]["label"] for i in xs])
    ax.axhline(0, color="k", lw=0.8)
    ax.set_ylabel("relative deviation of the discharge rate")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "deviation.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for x in rows[1:]:
        ax.errorbar(x["t_norm"], abs(x["delta"]), yerr=x["delta_se"], fmt="o", label=x["label"])
    ax.set_xscale("log")
    ax.set_xlabel("computation time / no-CG computation time")
    ax.set_ylabel("|relative deviation|")
    ax.set_title("Accuracy against cost")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "cost.png"), dpi=120)

    fig, axes = plt.subplots(1, len(rows), figsize=(3 * len(rows), 4), sharey=True)
    for ax, x in zip(axes, rows):
        snaps = sorted(f for f in os.listdir(os.path.join(HERE, "runs", x["name"])) if f.startswith("snap."))
        if not snaps:
            continue
        path = os.path.join(HERE, "runs", x["name"], sorted(snaps, key=lambda f: int(f.split(".")[1]))[len(snaps) // 2])
        lines = open(path).read().splitlines()
        k = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
        cols = lines[k].split()[2:]
        data = [dict(zip(cols, map(float, l.split()))) for l in lines[k + 1:]]
        sc = ax.scatter([d["x"] for d in data], [d["z"] for d in data], s=[2e5 * d["radius"] ** 2 for d in data],
                        c=[d["f_cgFactor"] for d in data], cmap="viridis", vmin=1, vmax=4)
        ax.set_title(x["label"])
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("z [m]")
    fig.colorbar(sc, ax=axes, label="CG factor")
    fig.savefig(os.path.join(HERE, "snapshots.png"), dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tend", type=float, default=0.3)
    ap.add_argument("--t0", type=float, default=0.1, help="start of the steady window [s]")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--bin", default=os.environ.get("LIGGGHTS_BIN", os.path.join(ROOT, "build", "liggghts")))
    args = ap.parse_args()
    t0 = time.time()
    if not args.plot_only:
        for name, label, var, paper in VARIANTS:
            if args.only and name not in args.only:
                continue
            run_one(name, var, args)
    rows = collect(args)
    write_csv(rows, args)
    plots(rows)


if __name__ == "__main__":
    main()
