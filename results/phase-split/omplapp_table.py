#!/usr/bin/env python3
"""Table I cells on OMPL.app's scenes, from batches' results.csv. Usage, from
the repository root:
  results/phase-split/omplapp_table.py SCENARIO NEW_CSV DEFAULT_CSV
      the paper's / with OMPL's timed phase split (mean, min-max over runs) /
      with the default split (the same); DEFAULT_CSV:
      results/omplapp/normal-ompl/results.csv
  results/phase-split/omplapp_table.py --cells SCENARIO=CSV ...
      per cell of path and compression: the paper's, the runs', and which
      side of the runs' min-max the paper's lies on
  results/phase-split/omplapp_table.py --by-degree SCENARIO CSV ...
      path and compression (means) against the originals' mean degree, one
      row per batch (one per phase split), below the paper's
SCENARIO: easy, cubicles, bugtrap or alpha.
"""
import collections
import csv
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "builtins-ompl"))
from side_by_side import DRIFTS, PAPER, PAPER_ORIGINAL  # noqa: E402  (the paper's Table I, in one place)
from paper_compression import implied  # noqa: E402

FIGURES = ["path", "compression", "vertices", "edges"]
SHOWN = ("0.04", "0.08", "0.16")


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


def paper(scenario, name, d):
    return PAPER[scenario][name][DRIFTS.index(float(d))]


def side(paper_value, values, above, below):
    if min(values) <= paper_value <= max(values):
        return "within"
    return above if min(values) > paper_value else below


def three_way(scenario, new_csv, default_csv):
    new, old = cells(new_csv, scenario), cells(default_csv, scenario)
    print("| scenario | figure | d=0.04 | d=0.08 | d=0.16 |\n|---|---|---|---|---|")
    for k, name in enumerate(FIGURES):
        row = [f"{paper(scenario, name, d)} / {spread([x[k] for x in new[d]])} / {spread([x[k] for x in old[d]])}"
               for d in SHOWN]
        print(f"| {scenario} | {name} | " + " | ".join(row) + " |")


def per_cell(pairs):
    print("| scenario | d | path: paper / runs | rsec's paths | compression: paper / runs | rsec compresses |\n"
          "|---|---|---|---|---|---|")
    for pair in pairs:
        scenario, path = pair.split("=", 1)
        runs = cells(path, scenario)
        for d in SHOWN:
            lengths, ratios = [x[0] for x in runs[d]], [x[1] for x in runs[d]]
            printed, own = paper(scenario, "compression", d), implied(scenario, DRIFTS.index(float(d)))
            compression, verdict = f"{printed}", side(printed, ratios, "more", "less")
            if abs(own - printed) > 0.05 * printed:  # a printed cell its own shares do not give (paper_compression.py)
                compression += f" (its shares: {own:.2f})"
                verdict += f" (than its shares: {side(own, ratios, 'more', 'less')})"
            print(f"| {scenario} | {d} | {paper(scenario, 'path', d)} / {spread(lengths)} | "
                  f"{side(paper(scenario, 'path', d), lengths, 'longer', 'shorter')} | {compression} / "
                  f"{spread(ratios)} | {verdict} |")


def mean_degree(path, scenario):
    rows = [r for r in csv.DictReader(open(path)) if r["kind"] == "original" and scenario in r["scenario"].lower()]
    return statistics.mean(2 * float(r["edges"]) / float(r["vertices"]) for r in rows)


def by_degree(scenario, paths):
    v, e = PAPER_ORIGINAL[scenario]
    print("| scenario | originals' degree | " + " | ".join(f"d={d}: path, compression" for d in SHOWN) + " |\n"
          "|---|---|" + "---|" * len(SHOWN))
    print(f"| {scenario} (paper) | {2 * e / v:.1f} | " +
          " | ".join(f"{paper(scenario, 'path', d)}, {paper(scenario, 'compression', d)}" for d in SHOWN) + " |")
    for path in sorted(paths, key=lambda p: mean_degree(p, scenario)):
        runs = cells(path, scenario)
        means = [f"{statistics.mean(x[0] for x in runs[d]):.1f}, {statistics.mean(x[1] for x in runs[d]):.2f}"
                 for d in SHOWN]
        print(f"| {scenario} | {mean_degree(path, scenario):.1f} | " + " | ".join(means) + " |")


if __name__ == "__main__":
    if sys.argv[1] == "--cells":
        per_cell(sys.argv[2:])
    elif sys.argv[1] == "--by-degree":
        by_degree(sys.argv[2], sys.argv[3:])
    else:
        three_way(*sys.argv[1:4])
