#!/usr/bin/env python3
"""The cost protocol: what a variant costs per simulated second of its steady phase, against a
reference, measured in one invocation on one machine.

  scripts/bench/cost.py SPEC.json [--reps 3] [--jobs 2] [--window STEPS] [--csv OUT.csv]

SPEC.json names an example and its variants, the first one being the reference:

  {"example": "conical_hopper", "window_steps": 2500,
   "variants": [{"name": "cg2", "restart": "path/conical.100000.restart", "dt": 4e-6,
                 "vars": {"size": "small", "mode": "cg", "l": "2", ...}}, ...]}

Each variant starts from a restart file of its own run at the same point of the discharge (the
same fill left in the hopper: the ladders write a checkpoint there) and runs `window_steps`
steps with the example's `-var cont 1` (a variant may give its own "window" in steps: the cost
is per simulated second, so windows of different lengths compare); paths are relative to the
spec file (a variant's "binary", relative to the checkout, times another build). The runs are
interleaved (reference, variant 1, variant 2, ..., then again, `--reps` times) and go to a pool
of `--jobs` workers, each pinned to a core of its own (one job per core, nothing else should run).

The cost of a run is CPU seconds per simulated second: ranks x LIGGGHTS' loop time / (steps x
dt); the set-up (reading the restart, the first neighbour build) is not in it. t_n is a
variant's median cost over the reference's median; its spread is the range of the per-
repetition ratios. per_entity = t_n / (mean entities / reference's x reference's dt / dt):
1 when a variant costs the same per entity and step as the reference; a second table splits
it over LIGGGHTS' loop-time sections (Pair, Neigh, Comm, Outpt, Other: the fixes are in
Other), beside the neighbours per entity and the neighbour builds per 1000 steps. Prints the
tables and the machine; --csv writes one row per variant.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mcgtools.mpi import mpi_launcher  # noqa: E402
from mcgtools.revision import git_revision, machine  # noqa: E402

LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
SECTION = re.compile(r"^(Pair|Neigh|Comm|Outpt|Other)\s+time \(%\) = [0-9.eE+-]+ \(([0-9.eE+-]+)\)")
SECTIONS = ("Pair", "Neigh", "Comm", "Outpt", "Other")  # LIGGGHTS' loop-time breakdown (fixes in Other)


def breakdown(out):
    """of the last run in a LIGGGHTS output: each section's share of the loop time, the
    neighbours per atom and the neighbour list builds"""
    last = out[out.rfind("Loop time of"):]
    shares = dict((m.group(1), float(m.group(2)) / 100.0) for m in map(SECTION.match, last.splitlines()) if m)
    neighs = re.search(r"Ave neighs/atom = ([0-9.eE+-]+)", last)
    builds = re.search(r"Neighbor list builds = (\d+)", last)
    return dict(shares=shares, neighs=float(neighs.group(1)) if neighs else float("nan"),
                builds=int(builds.group(1)) if builds else -1)


def restart_step(path):
    m = re.search(r"\.(\d+)\.restart$", path)
    return int(m.group(1)) if m else None


def one_run(spec_dir, example, v, window, core, keep):
    """one timed window of variant v on core `core`; returns dict(cost, loop, steps, atoms)"""
    restart = os.path.join(spec_dir, v["restart"])
    step = v.get("step", restart_step(restart))
    if step is None:
        raise RuntimeError("%s: give 'step' for restart file %s" % (v["name"], restart))
    dt = float(v["dt"])
    nopen = int(v["nopen"])
    wd = tempfile.mkdtemp(prefix="mcgcost-")
    window = int(v.get("window", window))
    tend = (step - nopen + window) * dt
    binary = os.environ.get("LIGGGHTS_BIN", os.path.join(ROOT, "build", "liggghts"))
    if "binary" in v:  # an A/B of two builds: the variant's own (relative to the checkout)
        binary = os.path.join(ROOT, v["binary"])
    cmd = [binary, "-in", v.get("script", "in.%s" % example), "-echo", "none", "-log", os.path.join(wd, "log"),
           "-var", "out", wd, "-var", "cont", "1", "-var", "restartfile", restart, "-var", "tend", "%.9g" % tend,
           "-var", "ckpt", "0"]
    for k, val in v.get("vars", {}).items():
        cmd += ["-var", k, str(val)]
    np_ = int(v.get("np", 1))
    cmd = mpi_launcher(np_) + cmd
    if core is not None and shutil.which("taskset") and np_ == 1:
        cmd = ["taskset", "-c", str(core)] + cmd
    p = subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", example), stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT)
    out = p.stdout.decode(errors="replace")
    loops = LOOP.findall(out)
    if p.returncode != 0 or not loops:
        raise RuntimeError("%s failed (rc %d) in %s:\n%s" % (v["name"], p.returncode, wd, out[-3000:]))
    loop, procs, steps, atoms = float(loops[-1][0]), int(loops[-1][1]), int(loops[-1][2]), int(loops[-1][3])
    first_atoms = None
    for line in out.splitlines():  # the first thermo line after the restart: the entities at the start
        s = line.split()
        if len(s) >= 2 and s[0] == str(step) and s[1].isdigit():
            first_atoms = int(s[1])
            break
    if not keep:
        shutil.rmtree(wd, ignore_errors=True)
    if steps != window:
        raise RuntimeError("%s ran %d steps, not the window's %d" % (v["name"], steps, window))
    return dict(cost=procs * loop / (steps * dt), loop=loop, steps=steps,
                atoms=0.5 * (atoms + (first_atoms if first_atoms is not None else atoms)), dt=dt, **breakdown(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--window", type=int, help="steps per timed window (default: the spec's window_steps)")
    ap.add_argument("--only", nargs="*", help="variants to time beside the reference")
    ap.add_argument("--csv")
    ap.add_argument("--keep", action="store_true", help="keep the runs' folders")
    a = ap.parse_args()
    if a.reps < 1 or a.jobs < 1:
        sys.exit("cost.py: --reps and --jobs must be at least 1")
    spec = json.load(open(a.spec))
    spec_dir = os.path.dirname(os.path.abspath(a.spec))
    window = a.window or int(spec["window_steps"])
    variants = spec["variants"]
    if a.only:
        variants = [variants[0]] + [v for v in variants[1:] if v["name"] in a.only]
    print("cost protocol: %s, %d variants, window %d steps, %d repetitions, %d job(s) at once, one per core"
          % (spec["example"], len(variants), window, a.reps, a.jobs))
    revision = git_revision(ROOT)  # at the start: the checkout may move on while the runs go
    print("machine: %s; revision %s" % (machine(), revision), flush=True)
    order = [(r, v) for r in range(a.reps) for v in variants]  # A B C ... A B C ...
    results = dict((v["name"], [None] * a.reps) for v in variants)
    free = list(range(a.jobs))
    lock = threading.Lock()

    def work(item):
        r, v = item
        with lock:
            core = free.pop(0)
        try:
            res = one_run(spec_dir, spec["example"], v, window, core if a.jobs > 1 else None, a.keep)
        finally:
            with lock:
                free.append(core)
        results[v["name"]][r] = res
        print("  rep %d %-22s %8.1f CPU s per simulated s  (loop %.1f s, %.0f entities)"
              % (r + 1, v["name"], res["cost"], res["loop"], res["atoms"]), flush=True)

    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for f in [pool.submit(work, it) for it in order]:
            f.result()
    ref = variants[0]["name"]
    rc = results[ref]
    rows = []
    for v in variants:
        rs = results[v["name"]]
        costs = [x["cost"] for x in rs]
        ratios = [x["cost"] / y["cost"] for x, y in zip(rs, rc)]
        ents = statistics.mean(x["atoms"] for x in rs)
        ents_ref = statistics.mean(x["atoms"] for x in rc)
        tn = statistics.median(costs) / statistics.median(x["cost"] for x in rc)
        model = ents / ents_ref * rc[0]["dt"] / rs[0]["dt"]
        rows.append(dict(variant=v["name"], cost_cpu_s_per_sim_s="%.4g" % statistics.median(costs),
                         cost_min="%.4g" % min(costs), cost_max="%.4g" % max(costs), t_n="%.4g" % tn,
                         t_n_min="%.4g" % min(ratios), t_n_max="%.4g" % max(ratios), entities="%.0f" % ents,
                         entity_step_ratio="%.4g" % model, per_entity="%.3g" % (tn / model), reps=a.reps,
                         window_steps=int(v.get("window", window)), dt=rs[0]["dt"]))
    print("\n%-22s %12s %10s %18s %10s %12s %10s" % ("variant", "CPU s/sim s", "t_n", "t_n range", "entities",
                                                  "N x dt ratio", "per entity"))
    for x in rows:
        print("%-22s %12s %10s %8s - %-8s %10s %12s %10s" % (x["variant"], x["cost_cpu_s_per_sim_s"], x["t_n"],
                                                          x["t_n_min"], x["t_n_max"], x["entities"],
                                                          x["entity_step_ratio"], x["per_entity"]))
    # where the cost per entity and step goes: each section's CPU time per entity and step
    # over the reference's whole (the sections of a variant sum to its per_entity), with the
    # neighbours per entity and the neighbour builds per 1000 steps (deterministic: no timing)
    def per_entity_step(x, sec=None):
        share = 1.0 if sec is None else x["shares"].get(sec, 0.0)
        return x["cost"] * x["dt"] / x["atoms"] * share
    tref = statistics.median(per_entity_step(x) for x in rc)
    print("\nper entity and step, over the reference's total: " + " ".join("%7s" % sct for sct in SECTIONS)
          + "   neighs/entity  builds/1000 steps")
    for v in variants:
        rs = results[v["name"]]
        parts = [statistics.median(per_entity_step(x, sct) for x in rs) / tref for sct in SECTIONS]
        print("%-47s " % v["name"] + " ".join("%7.3f" % q for q in parts)
              + "   %13.2f  %17.1f" % (statistics.median(x["neighs"] for x in rs),
                                        1000.0 * statistics.median(x["builds"] for x in rs) / rs[0]["steps"]))
        row = next(r for r in rows if r["variant"] == v["name"])
        for sct, q in zip(SECTIONS, parts):
            row["per_entity_" + sct.lower()] = "%.3g" % q
        row["neighs_per_entity"] = "%.3g" % statistics.median(x["neighs"] for x in rs)
        row["builds_per_1000_steps"] = "%.3g" % (1000.0 * statistics.median(x["builds"] for x in rs) / rs[0]["steps"])
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            f.write("# command: scripts/bench/cost.py %s --reps %d --jobs %d --window %d\n"
                    % (os.path.relpath(os.path.abspath(a.spec), ROOT), a.reps, a.jobs, window))
            f.write("# machine: %s; revision %s; reference %s\n" % (machine(), revision, ref))
            w = csv.DictWriter(f, list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        print("wrote %s" % a.csv)


if __name__ == "__main__":
    main()
