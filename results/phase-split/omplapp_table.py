#!/usr/bin/env python3
"""Table I cells on OMPL.app's scenes: the paper's / with OMPL's timed phase
split (mean, min-max over runs) / with the default split (the same), from two
batches' results.csv. Usage, from the repository root:
  results/phase-split/omplapp_table.py SCENARIO NEW_CSV DEFAULT_CSV
  (SCENARIO: easy, cubicles, bugtrap or alpha; DEFAULT_CSV: results/omplapp/normal-ompl/results.csv)
"""
import collections
import csv
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "builtins-ompl"))
from side_by_side import DRIFTS, PAPER  # noqa: E402  (the paper's Table I, in one place)

FIGURES = ["path", "compression", "vertices", "edges"]


def cells(path, scenario):
    out = collections.defaultdict(list)
    for r in csv.DictReader(open(path)):
        if r["kind"] == "rsec" and r["heuristic"] == "deg_sum" and scenario in r["scenario"].lower():
            out[r["drift"]].append((100 * float(r["path_degradation"]), float(r["compression"]),
                                    100 * float(r["vertices"]) / float(r["original_vertices"]),
                                    100 * float(r["edges"]) / float(r["original_edges"])))
    return out


def spread(values):
    return f"{statistics.mean(values):.2f} ({min(values):.2f}–{max(values):.2f})"


scenario, new, old = sys.argv[1], cells(sys.argv[2], sys.argv[1]), cells(sys.argv[3], sys.argv[1])
print("| scenario | figure | d=0.04 | d=0.08 | d=0.16 |\n|---|---|---|---|---|")
for k, name in enumerate(FIGURES):
    paper = PAPER[scenario][name]
    row = [f"{paper[DRIFTS.index(float(d))]} / {spread([x[k] for x in new[d]])} / {spread([x[k] for x in old[d]])}"
           for d in ("0.04", "0.08", "0.16")]
    print(f"| {scenario} | {name} | " + " | ".join(row) + " |")
