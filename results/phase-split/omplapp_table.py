#!/usr/bin/env python3
"""Table I cells on OMPL.app's scenes: the paper's / with OMPL's timed phase
split (mean, min-max over runs) / with the default split (the same), from two
batches' results.csv. Usage, from the repository root:
  results/phase-split/omplapp_table.py SCENARIO NEW_CSV DEFAULT_CSV
  (SCENARIO: bugtrap or alpha; DEFAULT_CSV: results/omplapp/normal-ompl/results.csv)
"""
import collections
import csv
import statistics
import sys

PAPER = {"bugtrap": {"0.04": (97.6, 2.9, 33.3, 33.4), "0.08": (95.1, 7.2, 12.3, 14.1), "0.16": (93.8, 25.8, 3.4, 3.9)},
         "alpha": {"0.04": (98.1, 3.23, 28.3, 31.4), "0.08": (97.1, 6.57, 11.6, 15.8), "0.16": (97.6, 16.3, 4.1, 6.5)}}
FIGURES = ["path", "compression", "vertices", "edges"]


def cells(path, scenario):
    out = collections.defaultdict(list)
    for r in csv.DictReader(open(path)):
        if r["kind"] == "rsec" and r["heuristic"] == "deg_sum" and scenario in r["scenario"]:
            out[r["drift"]].append((100 * float(r["path_degradation"]), float(r["compression"]),
                                    100 * float(r["vertices"]) / float(r["original_vertices"]),
                                    100 * float(r["edges"]) / float(r["original_edges"])))
    return out


def spread(values):
    return f"{statistics.mean(values):.2f} ({min(values):.2f}–{max(values):.2f})"


scenario, new, old = sys.argv[1], cells(sys.argv[2], sys.argv[1]), cells(sys.argv[3], sys.argv[1])
print("| scenario | figure | d=0.04 | d=0.08 | d=0.16 |\n|---|---|---|---|---|")
for k, name in enumerate(FIGURES):
    row = [f"{PAPER[scenario][d][k]} / {spread([x[k] for x in new[d]])} / {spread([x[k] for x in old[d]])}"
           for d in ("0.04", "0.08", "0.16")]
    print(f"| {scenario} | {name} | " + " | ".join(row) + " |")
