#!/usr/bin/env python3
"""The Table I rows of a perf/arm_table log, over the runs it holds (the
table arm_table prints at its end, for a log cut short)."""
import re
import sys
from collections import defaultdict

rows = defaultdict(list)
line_re = re.compile(r"run (\d+) (.+?)\s+\|V\|\s+(\d+) \|E\|\s+(\d+) compression\s+([\d.]+) path ([\d.]+) "
                     r"connectivity ([\d.]+)\s+([\d.]+) s")
for line in open(sys.argv[1]):
    m = line_re.match(line)
    if m:
        rows[m.group(2)].append((float(m.group(5)), float(m.group(6)), float(m.group(7)), float(m.group(8))))
print("| job | runs | compression (min-max) | path length (min-max) | connectivity | seconds |")
print("| --- | --- | --- | --- | --- | --- |")
for label, values in rows.items():
    c = [v[0] for v in values]
    p = [100 * v[1] for v in values]
    mean = lambda xs: sum(xs) / len(xs)
    print(f"| {label} | {len(values)} | {mean(c):.2f} ({min(c):.2f}-{max(c):.2f}) | {mean(p):.2f} % "
          f"({min(p):.2f}-{max(p):.2f}) | {mean([v[2] for v in values]):.3f} | {mean([v[3] for v in values]):.1f} |")
