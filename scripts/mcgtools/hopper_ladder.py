"""Shared driver of the hopper validation ladders (rectangular_hopper/, conical_hopper/).

A case names its example, its variants (LIGGGHTS variables), the paper's deviations and its
zone-placement study; this module runs the variants one after the other with the same binary,
rank count and machine (so their timings compare), then writes results.csv and the figures:
  discharge.png  discharged mass against time (paper Fig. 7a / 9a)
  deviation.png  delta = (rate - rate_ref) / rate_ref, ours beside the paper's (Fig. 7b / 9b)
  cost.png       |delta| against normalised computation time, the paper's points overlaid
  placement.png  delta against the distance of the finest zone from the orifice (orifice sizes)
  snapshots.png  a mid-discharge snapshot of each variant coloured by CG factor (Fig. 6 / 8)
  transitions.png  kinetic energy and solid fraction in the lowest two slot widths, shrunk mass
                 share in the slot (only where discharge.txt has these columns)
Each run's output goes to runs/<name>/ (not committed): log, discharge.txt, snapshots, its wall
time and the git revision it ran at. A variant with seeds runs once per seed (-var seed), in
runs/<name>_s<k>/ (k = 1, 2, ...), and is reported as the mean over its seeds with the standard
error of that mean; the single seeds show as grey dots in the figures.
"""
import argparse
import csv
import os
import sys
import textwrap

from . import progress
from .mpi import mpi_launcher
from .revision import git_revision
from .stats import discharge_rate
from .tables import read_table


class Variant:
    def __init__(self, name, label, var, lmin, lfill, paper_delta=None, paper_tnorm=None, zone_dist=None, main=True,
                 seeds=None):
        self.name, self.label, self.var, self.lmin, self.lfill = name, label, var, lmin, lfill
        self.seeds = seeds          # None: one run (runs/<name>); else one run per seed (runs/<name>_s<k>)
        self.paper_delta, self.paper_tnorm = paper_delta, paper_tnorm
        self.zone_dist = zone_dist  # finest zone's distance from the orifice, in orifice sizes
        self.main = main            # in the deviation/cost/snapshot figures (else: placement study only)


class Case:
    def __init__(self, here, example, script, variants, dt_of_lmin, size_note, title, lmax_color, ref_label,
                 projection=("x", "z"), slice_=None, tend=0.3, t0=0.1, cost=None):
        self.here, self.example, self.script, self.variants = here, example, script, variants
        self.dt_of_lmin, self.size_note, self.title = dt_of_lmin, size_note, title
        self.lmax_color, self.ref_label, self.projection = lmax_color, ref_label, projection
        self.tend, self.t0 = tend, t0  # default simulated discharge time and steady-window start
        self.slice = slice_  # (axis, half width): snapshots show only that slab of grains
        # (cost CSV of the cost protocol in here, {ladder variant: its row there}): cost.png's
        # t_n; without it cost.png shows the ladder's wall-time ratio, said so on its axis
        self.cost = cost
        # the checkout the driver lives in (validation/<case>/): its example, build and git
        self.root = os.path.dirname(os.path.dirname(os.path.abspath(here)))


def seed_runs(v, nmax=None):
    """(run folder name, seed) of each run of a variant: (name, None) without seeds, else
    (name_s<k>, seed k) for the first nmax seeds (all if nmax is None)"""
    if v.seeds is None:
        return [(v.name, None)]
    seeds = v.seeds if nmax is None else v.seeds[:nmax]
    return [("%s_s%d" % (v.name, k), s) for k, s in enumerate(seeds, 1)]


def run_one(case, v, args):
    """run a variant: its one run, or each of its seed runs that has not finished yet"""
    for name, seed in seed_runs(v, args.seeds):
        out = os.path.join(case.here, "runs", name)
        if seed is not None and os.path.exists(os.path.join(out, "wall_s")):
            print("%-10s skipped: finished run there already (wall_s)" % name, flush=True)
            continue
        _run(case, v, args, name, {} if seed is None else {"seed": str(seed)})


def _run(case, v, args, name, extra):
    out = os.path.join(case.here, "runs", name)
    os.makedirs(out, exist_ok=True)
    # -echo screen: the streamed output carries each run's planned length for the progress report
    cmd = [args.bin, "-in", case.script, "-echo", "screen", "-log", os.path.join(out, "log.liggghts"),
           "-var", "out", out, "-var", "tend", str(args.tend), "-var", "size", "small"]
    for k, val in list(v.var.items()) + list(extra.items()) + [tuple(kv.split("=", 1)) for kv in args.var]:
        cmd += ["-var", k, val]
    cmd = progress.line_buffered(cmd)
    if args.np > 1:
        cmd = mpi_launcher(args.np) + cmd
    # the output streams to stdout.txt as the run goes; progress every 30 s (in place on a terminal)
    label = "%s (%s)" % (name, args.progress_tag) if getattr(args, "progress_tag", None) else name
    rc, wall = progress.run(cmd, os.path.join(case.root, "examples", case.example), os.path.join(out, "stdout.txt"), label)
    if rc != 0:
        sys.exit("run %s failed (rc %d):\n%s" % (name, rc, open(os.path.join(out, "stdout.txt")).read()[-3000:]))
    with open(os.path.join(out, "wall_s"), "w") as f:
        f.write("%.2f\n" % wall)
    with open(os.path.join(out, "revision"), "w") as f:
        # a binary kept aside (--bin) names its revision in MCG_BIN_REVISION, as longrun's runs
        f.write((os.environ.get("MCG_BIN_REVISION") or git_revision(case.root)) + "\n")
    print("%-10s %.1f s" % (name, wall), flush=True)


def loop_time(log):
    t = 0.0
    for line in open(log):
        if line.startswith("Loop time of"):
            t += float(line.split()[3])
    return t


def represented0(log, lfill):
    """primary particles represented at the opening (after trimming to the fill height): the
    atoms of the 'run 0' after the trim, all of the fill factor, times lfill^3"""
    for line in open(log):
        if line.startswith("Loop time of") and " for 0 steps with " in line:
            return float(line.split(" for 0 steps with ")[1].split()[0]) * lfill ** 3
    return float("nan")


DIAG = ("ke_low_J", "solid_fraction_low", "shrunk_mass_share_slot")  # discharge.txt columns 6-8 (new runs)
DIAG_ALL = DIAG + ("growth_work_J",)  # and the work done by growth in the whole run (its log)


def growth_work(log):
    """work done by growth over the run [J], from fix mcg/factor's last report (0: no growth)"""
    w = 0.0
    for line in open(log, errors="replace"):
        if "work done by growth" in line:
            w = float(line.split("work done by growth")[1].split()[0])
    return w


def _mean(xs):
    return sum(xs) / len(xs)


def collect_run(case, v, out, args):
    """rate, window, timing and entities of one run in folder out"""
    d = read_table(os.path.join(out, "discharge.txt"))
    r, se, t0, t1 = discharge_rate(d, args.t0, None, 5)
    ents = [x[2] for x in d if x[0] >= t0]
    win = [x for x in d if t0 <= x[0] <= t1]
    diag = None
    if win and all(len(x) >= 8 for x in win):  # the diagnostics, over the steady window
        diag = dict((k, _mean([x[5 + i] for x in win])) for i, k in enumerate(DIAG))
    log = os.path.join(out, "log.liggghts")
    if diag is not None:
        diag["growth_work_J"] = growth_work(log)
    rev = os.path.join(out, "revision")
    return dict(rate=r, se=se, t0=t0, t1=t1, rep0=represented0(log, v.lfill), entities_mean=_mean(ents),
                loop_s=loop_time(log), wall_s=float(open(os.path.join(out, "wall_s")).read()),
                revision=open(rev).read().strip() if os.path.exists(rev) else "unknown", data=d, diag=diag, dir=out)


def collect(case, args):
    rows = []
    for v in case.variants:
        names = seed_runs(v, args.seeds)
        done = [n for n, _ in names if os.path.exists(os.path.join(case.here, "runs", n, "wall_s"))]
        if not done:
            print("no finished run for %s: left out" % v.name)
            continue
        if len(done) < len(names):
            print("%s: no finished run in %s: left out of its mean" % (v.name, ", ".join(
                n for n, _ in names if n not in done)))
        runs = [collect_run(case, v, os.path.join(case.here, "runs", n), args) for n in done]
        rates = [x["rate"] for x in runs]
        n = len(runs)
        if n > 1:  # standard error of the mean over the seeds
            mean = _mean(rates)
            se = (sum((r - mean) ** 2 for r in rates) / (n - 1) / n) ** 0.5
        else:
            se = runs[0]["se"]
        with_diag = [x["diag"] for x in runs if x["diag"] is not None]
        diag = dict((k, _mean([x[k] for x in with_diag])) for k in DIAG_ALL) if with_diag else None
        revs = sorted(set(x["revision"] for x in runs))
        rows.append(dict(v=v, rate=_mean(rates), se=se, t0=runs[0]["t0"], t1=min(x["t1"] for x in runs),
                         rep0=_mean([x["rep0"] for x in runs]),
                         entities_mean=_mean([x["entities_mean"] for x in runs]), dt=case.dt_of_lmin(v.lmin),
                         loop_s=_mean([x["loop_s"] for x in runs]), wall_s=_mean([x["wall_s"] for x in runs]),
                         wall_sum=sum(x["wall_s"] for x in runs), revision="/".join(revs), revisions=revs,
                         data=runs[0]["data"], dir=runs[0]["dir"], seed_rates=rates, diag=diag,
                         seed_diag=with_diag))
    if not rows or rows[0]["v"] is not case.variants[0]:
        sys.exit("the reference run (%s) is missing" % case.variants[0].name)
    ref = rows[0]
    for x in rows:
        x["delta"] = (x["rate"] - ref["rate"]) / ref["rate"]
        x["delta_se"] = 0.0 if x is ref else abs(x["rate"] / ref["rate"]) * (
            (x["se"] / x["rate"]) ** 2 + (ref["se"] / ref["rate"]) ** 2) ** 0.5
        x["seed_deltas"] = [(r - ref["rate"]) / ref["rate"] for r in x["seed_rates"]]  # against the reference mean
        x["t_norm"] = x["loop_s"] / ref["loop_s"]
        x["n_norm"] = x["entities_mean"] / ref["entities_mean"]
        x["dt_ratio"] = ref["dt"] / x["dt"]
        x["cost_model"] = x["n_norm"] * x["dt_ratio"]
    return rows


def write_csv(case, rows, args, argv):
    revs = sorted(set(r for x in rows for r in x["revisions"]))
    total_wall = sum(x["wall_sum"] for x in rows)
    path = os.path.join(case.here, "results.csv")
    rel = os.path.relpath(os.path.join(case.here, "run_ladder.py"), case.root)
    with open(path, "w", newline="") as f:
        f.write("# command: %s\n" % " ".join([rel] + argv))
        f.write("# git revision of the runs: %s; ladder wall time %.0f s (sum of the runs); %d rank(s); %s; "
                "runs one after the other on 1 core of a 2-core machine\n" % (", ".join(revs), total_wall, args.np,
                                                                            case.size_note))
        if any(x["v"].seeds is not None for x in rows):
            f.write("# seeded variants (n_seeds filled in): the mean over the seeds, its standard error from the "
                    "scatter between them (one seed: the block error); timings and entities the mean over the seeds\n")
        w = csv.writer(f)
        w.writerow(["variant", "rate_kg_s", "rate_stderr_kg_s", "delta", "delta_stderr", "paper_delta",
                    "zone_distance_orifice_sizes", "window_t0_s", "window_t1_s", "primary_particles_at_opening",
                    "mean_entities", "dt_s", "loop_time_s", "wall_s", "t_norm", "paper_t_norm", "entities_norm",
                    "dt_ratio", "t_norm_over_entities_x_dt_ratio", "n_seeds", "seed_rates_kg_s"] + list(DIAG_ALL))
        for x in rows:
            v = x["v"]
            w.writerow([v.label, "%.5g" % x["rate"], "%.2g" % x["se"], "%.4f" % x["delta"], "%.4f" % x["delta_se"],
                        "" if v.paper_delta is None else v.paper_delta,
                        "" if v.zone_dist is None else "%.3g" % v.zone_dist,
                        "%.3g" % x["t0"], "%.3g" % x["t1"], "%.0f" % x["rep0"], "%.0f" % x["entities_mean"],
                        "%.3g" % x["dt"], "%.1f" % x["loop_s"], "%.1f" % x["wall_s"], "%.4f" % x["t_norm"],
                        "" if v.paper_tnorm is None else v.paper_tnorm, "%.4f" % x["n_norm"], "%.3g" % x["dt_ratio"],
                        "%.3f" % (x["t_norm"] / x["cost_model"]),
                        "" if v.seeds is None else len(x["seed_rates"]),
                        "" if v.seeds is None else ";".join("%.5g" % r for r in x["seed_rates"])]
                       + ["" if x["diag"] is None else "%.4g" % x["diag"][k] for k in DIAG_ALL])
    print(open(path).read())


def _save(fig, case, name):
    fig.tight_layout()
    fig.savefig(os.path.join(case.here, name), dpi=120)
    import matplotlib.pyplot as plt
    plt.close(fig)


def _tick(label):
    """a long variant label on two lines"""
    return textwrap.fill(label, 16) if len(label) > 22 else label


def plots(case, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    shown = [x for x in rows if x["v"].main]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for x in shown:
        ax.plot([r[0] for r in x["data"]], [1e3 * r[1] for r in x["data"]], label=x["v"].label)
    ax.set_xlabel("time after opening [s]")
    ax.set_ylabel("discharged mass [g]")
    ax.set_title(case.title + ": discharge")
    ax.legend(fontsize=8)
    _save(fig, case, "discharge.png")

    fig, ax = plt.subplots(figsize=(1.2 * len(shown) + 2, 4))
    xs = range(1, len(shown))
    ax.bar([i - 0.2 for i in xs], [shown[i]["delta"] for i in xs], 0.4, yerr=[shown[i]["delta_se"] for i in xs],
           label="this work (reduced case)", capsize=3)
    ax.bar([i + 0.2 for i in xs], [shown[i]["v"].paper_delta or 0.0 for i in xs], 0.4, label="Brandt et al. 2024")
    seeded = [i for i in range(len(shown)) if shown[i]["v"].seeds is not None]
    for i in seeded:  # the single seeds against the reference mean (at 0: the reference's own)
        ds = shown[i]["seed_deltas"]
        ax.plot([i + (0.0 if i == 0 else -0.08)] * len(ds), ds, "o", ms=3.5, color="0.5", mec="0.2", mew=0.5,
                zorder=3, label="single seeds" if i == seeded[0] else None)
    ticks = ([0] if 0 in seeded else []) + list(xs)
    ax.set_xticks(ticks)
    ax.set_xticklabels([_tick(shown[i]["v"].label) for i in ticks], fontsize=8)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_ylabel("relative deviation of the discharge rate\nagainst " + case.ref_label)
    ax.legend(fontsize=8)
    _save(fig, case, "deviation.png")

    fig, ax = plt.subplots(figsize=(5.5, 4))
    if case.cost:
        _cost_by_protocol(case, rows, ax, plt)
        _save(fig, case, "cost.png")
    else:
        _cost_by_wall_ratio(case, shown, ax)
        _save(fig, case, "cost.png")
    _placement(case, rows, plt)


def _cost_by_protocol(case, rows, ax, plt):
    """|delta| against the cost protocol's t_n (with its range) of the variants it timed"""
    from .tables import read_variants
    csv_name, names = case.cost
    timed = read_variants(os.path.join(case.here, csv_name))
    k = 0
    for x in rows:
        row = timed.get(names.get(x["v"].name, ""))
        if row is None or x is rows[0]:
            continue
        tn, lo, hi = float(row["t_n"]), float(row["t_n_min"]), float(row["t_n_max"])
        ax.errorbar(tn, abs(x["delta"]), xerr=[[tn - lo], [hi - tn]], yerr=x["delta_se"], fmt="o", color="C%d" % k,
                    label="%s (%s)" % (x["v"].label, names[x["v"].name]))
        k += 1
    ax.set_xscale("log")
    ax.set_xlabel("t_n: cost / %s cost, by the cost protocol (%s)" % (case.ref_label, csv_name))
    ax.set_ylabel("|relative deviation|")
    ax.set_ylim(bottom=0.0)
    ax.set_title("Accuracy against cost")
    ax.legend(fontsize=7)


def _cost_by_wall_ratio(case, shown, ax):
    for k, x in enumerate(shown[1:]):
        c = "C%d" % k
        ax.errorbar(x["t_norm"], abs(x["delta"]), yerr=x["delta_se"], fmt="o", color=c, label=x["v"].label)
        if x["v"].paper_tnorm is not None and x["v"].paper_delta is not None:
            ax.plot(x["v"].paper_tnorm, abs(x["v"].paper_delta), "s", mfc="none", color=c)
    seeded = [x for x in shown if x["v"].seeds is not None]
    for x in seeded:  # the single seeds beside the mean (the reference's at t/t_ref = 1)
        ds = [abs(d) for d in x["seed_deltas"]]
        ax.plot([x["t_norm"] * (1.0 if x is shown[0] else 1.1)] * len(ds), ds, "o", ms=3, color="0.5", mec="0.2",
                mew=0.5, label="single seeds" if x is seeded[0] else None)
    ax.plot([], [], "ks", mfc="none", label="paper (open squares)")
    ax.set_xscale("log")
    ax.set_xlabel("wall time / %s wall time (runs that shared the cores;\nnot the cost protocol)" % case.ref_label)
    ax.set_ylabel("|relative deviation|")
    ax.set_title("Accuracy against cost")
    ax.legend(fontsize=8)


def _placement(case, rows, plt):
    """placement.png (the zone-placement study), snapshots.png and the rest of the figures"""
    shown = [x for x in rows if x["v"].main]
    study = [x for x in rows if x["v"].zone_dist is not None]
    if study:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        groups = {}
        for x in study:
            groups.setdefault(getattr(x["v"], "group", None) or x["v"].label.split(" (")[0], []).append(x)
        for g, xs_ in groups.items():
            xs_ = sorted(xs_, key=lambda x: x["v"].zone_dist)
            ax.errorbar([x["v"].zone_dist for x in xs_], [x["delta"] for x in xs_], yerr=[x["delta_se"] for x in xs_],
                        fmt="o-", capsize=3, label=g)
            for x in xs_:
                ax.annotate("N/N_ref %.3f" % x["n_norm"], (x["v"].zone_dist, x["delta"]), fontsize=7,
                            textcoords="offset points", xytext=(4, 4))
                if x["v"].seeds is not None:
                    ax.plot([x["v"].zone_dist + 0.03] * len(x["seed_deltas"]), x["seed_deltas"], "o", ms=3, color="0.5",
                            mec="0.2", mew=0.5, zorder=3)
        ax.axhline(0, color="k", lw=0.8)
        ax.set_xlabel("height of the finest refinement zone above the orifice [orifice sizes]")
        ax.set_ylabel("relative deviation of the discharge rate")
        ax.set_title(case.title + ": zone placement")
        ax.legend(fontsize=8)
        _save(fig, case, "placement.png")

    fig, axes = plt.subplots(1, len(shown), figsize=(2.6 * len(shown), 4.2), sharey=True)
    sc = None
    px, pz = case.projection
    for ax, x in zip(axes, shown):
        d = x["dir"]  # a seeded variant: its first seed run
        snaps = sorted((f for f in os.listdir(d) if f.startswith("snap.")), key=lambda f: int(f.split(".")[1]))
        if not snaps:
            continue
        lines = open(os.path.join(d, snaps[len(snaps) // 2])).read().splitlines()
        k = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
        cols = lines[k].split()[2:]
        data = [dict(zip(cols, map(float, l.split()))) for l in lines[k + 1:]]
        if case.slice:
            ax_, half = case.slice
            data = [p for p in data if abs(p[ax_]) < half]
        if not data:
            continue
        width = max(p[px] for p in data) - min(p[px] for p in data) or 1.0
        pts_per_m = 2.6 * 72 * 0.75 / width  # marker areas in pt^2 that match the grain sizes
        sc = ax.scatter([p[px] for p in data], [p[pz] for p in data], s=[(1.6 * p["radius"] * pts_per_m) ** 2 for p in data],
                        c=[p["f_cgFactor"] for p in data], cmap="viridis", vmin=1, vmax=case.lmax_color, lw=0)
        ax.set_title(_tick(x["v"].label), fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlabel(px + " [m]")
    axes[0].set_ylabel(pz + " [m]")
    if sc is not None:
        fig.colorbar(sc, ax=list(axes), label="CG factor")
    fig.savefig(os.path.join(case.here, "snapshots.png"), dpi=110)
    plt.close(fig)

    diag = [x for x in rows if x["diag"] is not None]
    if diag:
        fig, axes = plt.subplots(1, 4, figsize=(max(12.0, 4 * (0.45 * len(diag) + 1)), 4.4))
        titles = ("kinetic energy, lowest two slot widths [J]", "solid fraction, lowest two slot widths",
                  "shrunk mass share in the slot", "work done by growth in the run [J]")
        for ax, k, t in zip(axes, DIAG_ALL, titles):
            ax.bar(range(len(diag)), [x["diag"][k] for x in diag], 0.6, color="C0")
            for i, x in enumerate(diag):
                if x["v"].seeds is not None:
                    ax.plot([i] * len(x["seed_diag"]), [y[k] for y in x["seed_diag"]], "o", ms=3, color="0.5",
                            mec="0.2", mew=0.5)
            ax.set_xticks(range(len(diag)))
            ax.set_xticklabels([x["v"].label for x in diag], fontsize=7, rotation=35, ha="right")
            ax.set_title(t, fontsize=9)
        fig.suptitle(case.title + ": next to the slot, steady window (bars: mean over seeds; dots: single seeds)",
                     fontsize=9)
        _save(fig, case, "transitions.png")


def main(case, argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        import matplotlib  # noqa: F401
    except ImportError:  # the figures need the project's virtual environment
        venv = os.path.join(case.root, ".venv", "bin", "python")
        if os.path.exists(venv) and os.path.realpath(sys.executable) != os.path.realpath(venv):
            os.execv(venv, [venv, os.path.abspath(sys.argv[0])] + argv)
        sys.exit("matplotlib is missing: run scripts/setup (it creates .venv with the pinned requirements)")
    ap = argparse.ArgumentParser(description=sys.modules["__main__"].__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tend", type=float, default=case.tend, help="simulated discharge time [s]")
    ap.add_argument("--t0", type=float, default=case.t0, help="start of the steady window [s]")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--only", nargs="*", help="run only these variants (the rest keep their earlier runs)")
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--seeds", type=int, metavar="N",
                    help="run and collect only the first N seeds of each variant with seeds (default: all)")
    ap.add_argument("--bin", default=os.environ.get("LIGGGHTS_BIN", os.path.join(case.root, "build", "liggghts")))
    ap.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                    help="another input variable for every run (e.g. nsnap=30 for more snapshots); "
                         "it does not change the variant or its folder")
    args = ap.parse_args(argv)
    for kv in args.var:
        if "=" not in kv or not kv.split("=", 1)[0]:
            sys.exit("--var takes NAME=VALUE, got %r" % kv)
    if args.seeds is not None and args.seeds < 1:
        sys.exit("--seeds needs at least 1")
    known = [v.name for v in case.variants]
    for n in args.only or []:
        if n not in known:
            sys.exit("unknown variant %s (known: %s)" % (n, ", ".join(known)))
    if not args.plot_only:
        todo = [v for v in case.variants if not args.only or v.name in args.only]
        for k, v in enumerate(todo, 1):
            args.progress_tag = "variant %d of %d" % (k, len(todo))
            run_one(case, v, args)
    rows = collect(case, args)
    write_csv(case, rows, args, argv)
    plots(case, rows)
