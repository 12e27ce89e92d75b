#!/usr/bin/env python3
"""Rows of the join-share table from rsec evaluate --json reports: for each
sparse roadmap, its compression, raw path length (sum sparse / sum
original), the path length joined alike (sum joined_alike / sum original:
joining where the sparse path joins, crossing as the original does), and
join_excess_share (the share of the excess that joining alike already costs)."""
import json
import sys

print("| scenario | roadmap | compression | raw path | joined alike | crossing's stretch | joins' share of the excess |")
print("|---|---|---|---|---|---|---|")
for f in sys.argv[1:]:
    r = json.load(open(f))
    for sp in r["sparse"]:
        c = sp["comparison"]
        q = [x for x in c["queries"] if "joined_alike" in x]
        o = sum(x["original"] for x in q)
        s = sum(x["sparse"] for x in q)
        a = sum(x["joined_alike"] for x in q)
        share = c.get("join_excess_share")
        print(f"| {r['scenario']} | {sp['file']} | {c['compression']:.1f} | {100 * s / o:.1f} % | "
              f"{100 * a / o:.1f} % | {100 * s / a:.1f} % | {'—' if share is None else f'{100 * share:.0f} %'} |")
