#!/usr/bin/env python3
"""Issue 27's test of a re-insertion rule: per scenario and drift bound, its
compression and path length (mean over runs) against the paper rule's
run-to-run spread (min-max), both RSEC deg_sum from batch results.csv files.
A rule may become the default only if every cell is inside the spread.

Usage, from the repository root:
  results/round3/reinsert/compare.py PAPER_RULE_CSV NEW_RULE_CSV RULE
  e.g. ... results/round2-normal/results.csv results/round3/reinsert/normal/results.csv changed
"""
import csv
import statistics
import sys
from collections import defaultdict


def load(path, rule):
    cells = defaultdict(list)
    for row in csv.DictReader(open(path)):
        if row["kind"] == "rsec" and row["heuristic"] == "deg_sum" and row.get("reinsert", "paper") in (rule, ""):
            cells[row["scenario"], round(float(row["drift"]), 4)].append(
                (float(row["compression"]), 100 * float(row["path_degradation"])))
    return cells


def main(paper_csv, new_csv, rule):
    paper, new = load(paper_csv, "paper"), load(new_csv, rule)
    print("| scenario | d | paper rule: compression (min–max) | %s | paper rule: path %% (min–max) | %s | inside |" % (rule, rule))
    print("|---|---|---|---|---|---|---|")
    inside_all = True
    for key in sorted(new):
        if key not in paper:
            continue
        p, n = paper[key], new[key]
        cells, inside = [], True
        for i in (0, 1):
            values = [v[i] for v in p]
            mean = statistics.mean(v[i] for v in n)
            inside &= min(values) <= mean <= max(values)
            f = "%.2f" if i == 0 else "%.1f"
            cells += [(f + " (" + f + "–" + f + ")") % (statistics.mean(values), min(values), max(values)),
                      (f + " (%d runs)") % (mean, len(n))]
        inside_all &= inside
        print("| %s | %g | %s | %s | %s | %s | %s |" % (key[0], key[1], *cells, "yes" if inside else "no"))
    print("\nEvery cell inside the paper rule's spread: %s" % ("yes" if inside_all else "no"))


if __name__ == "__main__":
    main(*sys.argv[1:4])
