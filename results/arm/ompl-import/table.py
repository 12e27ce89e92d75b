#!/usr/bin/python3
"""The rows of the OMPL-built Panda roadmaps that
ompl-import.sh sparsified, from the evaluation JSON of each (copied here as
nN-seedS.json): compression and path degradation per drift and run."""
import glob, json, os, re, sys

here = os.path.dirname(os.path.abspath(__file__))
rows = {}
for f in sorted(glob.glob(os.path.join(here, "n*-seed*.json"))):
    n, seed = map(int, re.search(r"n(\d+)(?:-d[0-9.]+)?-seed(\d+)", f).groups())
    j = json.load(open(f))
    for s in j["sparse"]:
        c = s["comparison"]
        rows.setdefault((n, s["parameters"]["drift"]), []).append(
            (seed, c["compression"], c["path_degradation"], c["worst_query_ratio"], s["evaluation"]["connectivity"]))
print("| vertices | drift | runs | compression per run | min | path length per run | max | worst query (max) | connectivity (min) |")
print("|---|---|---|---|---|---|---|---|---|")
for (n, d), r in sorted(rows.items()):
    print(f"| {n} | {d} | {len(r)} | {', '.join(f'{x[1]:.2f}' for x in r)} | {min(x[1] for x in r):.2f} | "
          f"{', '.join(f'{100 * x[2]:.1f} %' for x in r)} | {100 * max(x[2] for x in r):.1f} % | "
          f"{max(x[3] for x in r):.2f} | {100 * min(x[4] for x in r):.1f} % |")
