#!/usr/bin/env python3
"""Table I cells on OMPL.app's four scenes under each query protocol beside
the paper's, from a batch's results.jsonl: paper / mean (min-max over runs)
of path length (%) and compression.
Usage: protocols_table.py OUT/normal-ompl/results.jsonl   (results/omplapp/protocols.md, results/builtins-ompl/protocols.md)"""
import json, sys, collections
paper = {  # Table I of the paper, deg_sum, columns d = 0.04, 0.08, 0.16 (printed 0.4, 0.8, 0.16)
    "easy": {"path": [98.1, 97.5, 99.1], "compression": [3.37, 11.4, 17.6]},
    "cubicles": {"path": [98.1, 101.2, 99.2], "compression": [5.58, 18.85, 53]},
    "bugtrap": {"path": [97.6, 95.1, 93.8], "compression": [2.9, 7.2, 25.8]},
    "alpha": {"path": [98.1, 97.1, 97.6], "compression": [3.23, 6.57, 16.3]},
}
drifts = [0.04, 0.08, 0.16]
cells = collections.defaultdict(list)
for line in open(sys.argv[1]):
    if not line.strip(): continue
    r = json.loads(line)
    if r.get("kind") != "rsec" or r["parameters"].get("heuristic") != "deg_sum": continue
    d = r["parameters"]["drift"]
    if d not in drifts: continue
    sc = r["original"]["scenario"].lower().replace("-1.0", "")
    for p in ("joined", "graph", "vertices"):
        cells[(sc, d, p)].append(100 * r["by_protocol"][p]["path_degradation"])
    cells[(sc, d, "compression")].append(r["comparison"]["compression"])
def fmt(v, digits=1):
    return f"{sum(v)/len(v):.{digits}f} ({min(v):.{digits}f}–{max(v):.{digits}f})" if v else "-"
print("| scenario | figure | " + " | ".join(f"d={d}" for d in drifts) + " |")
print("|---|---|" + "---|" * len(drifts))
for sc in ("easy", "cubicles", "bugtrap", "alpha"):
    for fig in ("joined", "graph", "vertices", "compression"):
        key = "compression" if fig == "compression" else "path"
        row = []
        for i, d in enumerate(drifts):
            row.append(f"{paper[sc][key][i]} / " + fmt(cells[(sc, d, fig)], 2 if fig == "compression" else 1))
        label = "compression" if fig == "compression" else f"path, {fig}"
        print(f"| {sc} | {label} | " + " | ".join(row) + " |")
