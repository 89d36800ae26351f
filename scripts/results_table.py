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
rectangular hopper in the paper's box (validation/rectangular_hopper/paper.csv; its t_n
estimated as the conical one's, from the reduced slab's no CG in its cost_small.csv).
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
    # the rectangular hopper in the paper's box: no delta until its no-CG run exists; t_n
    # estimated from the reduced slab's no CG in full flow (cost_small.csv), scaled to the box's
    # grains (the primaries the MCG run holds)
    rect_dir = os.path.join(ROOT, "validation", "rectangular_hopper")
    rect = os.path.join(rect_dir, "paper.csv")
    rflow = read_variants(os.path.join(rect_dir, "cost_small.csv"))
    if os.path.exists(rect):
        for name, r in rows(rect).items():
            if name == "nocg":
                continue
            primaries = float(r["primaries_at_opening"])
            est = "(no flowing reference yet)"
            if name in rflow and "small_nocg" in rflow:
                ref = float(rflow["small_nocg"]["cost_cpu_s_per_sim_s"]) * primaries / float(
                    rflow["small_nocg"]["entities"])
                est = "est. %.2g" % (float(rflow[name]["cost_cpu_s_per_sim_s"]) / ref)
            out.append("| rectangular hopper: %s | %.2f s | (no CG in the box yet; %.3g kg/s against "
                       "the paper's no CG %.2g) | %+.3f | %.2g (of no CG) | %s | |" % (
                           r["label"], float(r["t_discharged_s"]), float(r["rate_kg_s"]), RECT_PAPER_RATE,
                           RECT_PAPER_DELTA, float(r["entities_mean"]) / primaries, est))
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
