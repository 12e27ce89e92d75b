#!/usr/bin/env python3
"""Exit 0 when two batch job directories hold the same jobs with the same
results; print the differences. Measurements of work are left aside: times
(keys ending in "seconds"), collision-check and distance-query counts,
which depend on what the process ran before (a scenario's clearance cache is
warm after the run's first job), and the local planner's calls, which
depend on the thread count (speculation, a failure found first)."""
import json
import pathlib
import sys


MEASUREMENTS = ("seconds", "collision_checks", "distance_queries", "motion_checks", "motions_skipped",
                "local_planner_calls", "wasted_evaluations")


def without_measurements(value):
    if isinstance(value, dict):
        return {k: without_measurements(v) for k, v in value.items() if not k.endswith(MEASUREMENTS)}
    if isinstance(value, list):
        return [without_measurements(v) for v in value]
    return value


def jobs(directory):
    return {p.name: without_measurements(json.loads(p.read_text())) for p in pathlib.Path(directory).glob("*.json")}


a, b = jobs(sys.argv[1]), jobs(sys.argv[2])
problems = [f"only in {sys.argv[1]}: {n}" for n in sorted(a.keys() - b.keys())]
problems += [f"only in {sys.argv[2]}: {n}" for n in sorted(b.keys() - a.keys())]
problems += [f"differs: {n}" for n in sorted(a.keys() & b.keys()) if a[n] != b[n]]
if not a:
    problems.append(f"no job files in {sys.argv[1]}")
print("\n".join(problems) if problems else f"{len(a)} jobs identical (measurements of work aside)")
sys.exit(1 if problems else 0)
