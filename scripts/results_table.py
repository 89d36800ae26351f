#!/usr/bin/env python3
"""The README's headline table, made from the committed validation CSVs (so that it cannot
drift from them).

  scripts/results_table.py           rewrite the table between the README's markers
  scripts/results_table.py --check   exit 1 (and say so) when the README's table is not the CSVs'

Rows: the conical hopper at the paper's size (validation/conical_hopper/paper.csv for the
rates, cost_paper.csv for the cost protocol's t_n against the paper-size lattice reference,
cost_small.csv for the estimate against the reduced reference in full flow, scaled to the
paper-size reference's grains), with the paper's numbers beside ours; the rows are the
variants as the example runs them (neighbour style bin) unless a row of style multi is in the
cost files (the conical example's MCG default), which then gives the cost; and the
rectangular hopper in the paper's box (validation/rectangular_hopper/paper.csv for the rates:
the delta against the box's own no CG once that row has 0.3 s of discharge; cost_paper.csv
for the cost protocol's t_n, both variants from their own state 0.1 s into the discharge).
"""
import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mcgtools.tables import read_variants  # noqa: E402
README = os.path.join(ROOT, "README.md")
BEGIN, END = "<!-- results:begin (scripts/results_table.py) -->", "<!-- results:end -->"
CONICAL = os.path.join(ROOT, "validation", "conical_hopper")
RECT_PAPER_RATE = 0.17    # kg/s, the paper's no CG (Table 2)
RECT_PAPER_DELTA = -0.018  # the paper's MCG 4/2/1 (Table 2)


def rows(path):
    if not os.path.exists(path):
        sys.exit("results_table: %s is missing" % os.path.relpath(path, ROOT))
    return read_variants(path)


def table():
    rates = rows(os.path.join(CONICAL, "paper.csv"))
    cost = rows(os.path.join(CONICAL, "cost_paper.csv"))
    flow = rows(os.path.join(CONICAL, "cost_small.csv"))
    ref_flow = float(flow["cg2_small"]["cost_cpu_s_per_sim_s"]) * float(cost["cg2"]["entities"]) / \
        float(flow["cg2_small"]["entities"])
    out = ["| at the paper's size | discharged | delta (ours) | delta (paper) | entities / reference | "
           "t_n (ours: bound; est.) | t_n (paper) |", "|---|---|---|---|---|---|---|"]
    for name, r in rates.items():
        key = name + "_multi" if name + "_multi" in cost else name
        c = cost.get(key, {})
        t = float(r["t_discharged_s"])
        delta = "%+.3f" % float(r["delta_vs_reduced_cg2"]) if t >= 0.3 else "(running)"
        fkey = name + "_multi" if name + "_multi" in flow else name
        est = ("; %.2g" % (float(flow[fkey]["cost_cpu_s_per_sim_s"]) / ref_flow)) if fkey in flow else ""
        out.append("| conical hopper: %s | %.2f s | %s | %+.3f | %s | %s%s | %s |" % (
            r["label"], t, delta, float(r["paper_delta"]),
            ("%.2g" % float(c["entity_step_ratio"])) if c else "",
            ("<= %.2g" % float(c["t_n"])) if c else "", est, r["paper_t_norm"]))
    # the rectangular hopper in the paper's box: the delta against its own no CG once that has
    # run 0.3 s; t_n by the protocol (cost_paper.csv)
    rect_dir = os.path.join(ROOT, "validation", "rectangular_hopper")
    rect = os.path.join(rect_dir, "paper.csv")
    rcost = read_variants(os.path.join(rect_dir, "cost_paper.csv"))
    if os.path.exists(rect):
        runs = rows(rect)
        ref = runs.get("nocg")
        ref_ok = ref is not None and float(ref["t_discharged_s"]) >= 0.3
        for name, r in runs.items():
            if name == "nocg":
                continue
            rate = float(r["rate_kg_s"])
            if ref_ok:
                delta = "%+.3f" % (rate / float(ref["rate_kg_s"]) - 1.0)
            else:
                delta = "(no CG in the box still running; %.3g kg/s against the paper's no CG %.2g)" % (
                    rate, RECT_PAPER_RATE)
            c = rcost.get(name)
            ent = ("%.3g" % float(c["entity_step_ratio"])) if c else "%.2g (of no CG)" % (
                float(r["entities_mean"]) / float(r["primaries_at_opening"]))
            out.append("| rectangular hopper: %s | %.2f s | %s | %+.3f | %s | %s | |" % (
                r["label"], float(r["t_discharged_s"]), delta, RECT_PAPER_DELTA, ent,
                ("%.3g" % float(c["t_n"])) if c else ""))
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    text = open(README).read()
    if BEGIN not in text or END not in text:
        sys.exit("results_table: the README has no %s ... %s markers" % (BEGIN, END))
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = head + BEGIN + "\n" + table() + "\n" + END + tail
    if a.check:
        if new != text:
            sys.exit("results_table: README.md's results table differs from the CSVs: run scripts/results_table.py")
        print("results_table: README.md's table is the CSVs'")
        return
    with open(README, "w") as f:
        f.write(new)
    print("results_table: README.md rewritten")


if __name__ == "__main__":
    main()
