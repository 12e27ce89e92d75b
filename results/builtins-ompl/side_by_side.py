#!/usr/bin/env python3
"""Table I and Table II side by side: the paper's, ours on OMPL-built roadmaps
(mean and min-max over runs) and ours on k-nearest roadmaps (mean), from the
batches' results.csv files.

Usage: side_by_side.py OMPL_BUILT_CSV KNN_CSV  (run from the repository root:
  results/builtins-ompl/side_by_side.py \
    results/builtins-ompl/normal-ompl/results.csv results/builtins-knearest/normal/results.csv)
"""
import csv
import statistics
import sys
from collections import defaultdict

DRIFTS = [0.01, 0.02, 0.04, 0.08, 0.16]
# The paper's Table I (columns printed as d = 0.1 ... 0.16, read as 0.01 ... 0.16).
PAPER = {
    "easy": {"path": [99.8, 99.2, 98.1, 97.5, 99.1], "compression": [1.16, 1.82, 3.37, 11.4, 17.6],
             "vertices": [87.2, 59.0, 26.2, 10.1, 3.6], "edges": [85.7, 54.0, 30.4, 14.0, 6.1]},
    "cubicles": {"path": [99.9, 99.5, 98.1, 101.2, 99.2], "compression": [1.33, 2.27, 5.58, 18.85, 53],
                 "vertices": [76.8, 45.6, 16.4, 5.3, 2.0], "edges": [74.8, 43.7, 18.3, 5.3, 1.9]},
    "bugtrap": {"path": [100, 99.6, 97.6, 95.1, 93.8], "compression": [1.03, 1.6, 2.9, 7.2, 25.8],
                "vertices": [95.8, 66.9, 33.3, 12.3, 3.4], "edges": [97.1, 61.6, 33.4, 14.1, 3.9]},
    "alpha": {"path": [99.9, 99.3, 98.1, 97.1, 97.6], "compression": [1.09, 1.74, 3.23, 6.57, 16.3],
              "vertices": [92.1, 61.3, 28.3, 11.6, 4.1], "edges": [91.8, 56.8, 31.4, 15.8, 6.5]},
}
# The paper's original roadmaps (Table I's "original" column): vertices, edges.
PAPER_ORIGINAL = {"easy": (5016, 48866), "cubicles": (5004, 45217), "bugtrap": (5011, 66053), "alpha": (5053, 62294)}
PAPER_CONNECTIVITY = {"easy": (100, 100), "cubicles": (99.9, 97.2), "bugtrap": (100, 100), "alpha": (100, 100)}


def figures(row):
    """A deg_sum RSEC row's Table I figures, in percent where the paper's are."""
    original_v, original_e = float(row["original_vertices"]), float(row["original_edges"])
    return {"path": 100 * float(row["path_degradation"]), "compression": float(row["compression"]),
            "vertices": 100 * float(row["vertices"]) / original_v, "edges": 100 * float(row["edges"]) / original_e}


def paper_rsec(row):
    """Only the paper's RSEC: deg_sum with no guard, repair or other re-insertion rule."""
    extras = ("max_stretch", "repair_stretch", "repair_queries")  # redraws only count under reinsert=changed
    return (row["kind"] == "rsec" and row["heuristic"] == "deg_sum" and row.get("reinsert", "paper") in ("", "paper")
            and all(row.get(k) in (None, "", "0") for k in extras))


def load(path):
    cells = defaultdict(list)  # (scenario, drift) -> [figures per run]
    connectivity = defaultdict(lambda: ([], []))  # scenario -> (originals, RSEC at 0.16)
    for row in csv.DictReader(open(path)):
        if row["kind"] == "original":
            connectivity[row["scenario"]][0].append(100 * float(row["connectivity"]))
        elif paper_rsec(row):
            drift = round(float(row["drift"]), 4)
            cells[row["scenario"], drift].append(figures(row))
            if drift == 0.16:
                connectivity[row["scenario"]][1].append(100 * float(row["connectivity"]))
    return cells, connectivity


def cell(runs, figure, spread):
    values = [r[figure] for r in runs]
    if not values:
        return "-"
    f = "%.2f" if figure == "compression" else "%.1f"
    text = f % statistics.mean(values)
    if spread and len(values) > 1:
        text += " (" + f % min(values) + "–" + f % max(values) + ")"
    return text


def main(ompl_csv, knn_csv):
    ours, ours_conn = load(ompl_csv)
    knn, knn_conn = load(knn_csv)
    runs = {sc: min(len(ours[sc, d]) for d in DRIFTS) for sc in PAPER}
    print("Each cell: paper / OMPL-built, mean (min–max over runs) / k-nearest, mean. Path, vertices and edges in %.\n")
    print("| scenario | figure | " + " | ".join("d=%g" % d for d in DRIFTS) + " |")
    print("|---|---|" + "---|" * len(DRIFTS))
    for sc, table in PAPER.items():
        for figure, paper in table.items():
            cells = [("%g" % p) + " / " + cell(ours[sc, d], figure, True) + " / " + cell(knn[sc, d], figure, False)
                     for p, d in zip(paper, DRIFTS)]
            print("| %s (%d runs) | %s | %s |" % (sc, runs[sc], figure, " | ".join(cells)))
    print("\nTable II, RSEC at d = 0.16: the share of random valid states that connect (mean over runs).\n")
    print("| scenario | paper PRM* / RSEC | OMPL-built PRM* / RSEC | k-nearest PRM* / RSEC |")
    print("|---|---|---|---|")
    mean = lambda v: "%.1f" % statistics.mean(v) if v else "-"
    for sc, (p_orig, p_rsec) in PAPER_CONNECTIVITY.items():
        o, k = ours_conn[sc], knn_conn[sc]
        print("| %s | %g / %g | %s / %s | %s / %s |" % (sc, p_orig, p_rsec, mean(o[0]), mean(o[1]), mean(k[0]), mean(k[1])))


if __name__ == "__main__":
    main(*sys.argv[1:3])
