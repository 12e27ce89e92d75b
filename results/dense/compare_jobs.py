#!/usr/bin/env python3
"""Compares two folders of batch job files, job by job.

Usage: compare_jobs.py COMMITTED_JOBS NEW_JOBS

Every job of COMMITTED_JOBS must be in NEW_JOBS with the same evaluation and
comparison (the answers: sizes, queries, path lengths, connectivity); the
work counts (attempts, checks, distance queries) and seconds, in the job and
inside its evaluation, may differ, as they do between builds that find the
same answers by other routes. Prints one line
per job that differs, the sum of seconds of each folder, and a summary line;
exits 1 if any answer differs or a job is missing.
"""
import json
import pathlib
import sys

ANSWERS = ("evaluation", "comparison")
WORK = ("attempts", "collision_checks", "distance_queries")


def answers(value):
    """The value without its work counts and timings, at any depth."""
    if isinstance(value, dict):
        return {k: answers(v) for k, v in value.items() if k not in WORK and "seconds" not in k}
    if isinstance(value, list):
        return [answers(v) for v in value]
    return value


def load(folder):
    return {p.name: json.loads(p.read_text()) for p in sorted(pathlib.Path(folder).glob("*.json"))}


def main(committed_dir, new_dir):
    committed, new = load(committed_dir), load(new_dir)
    differ = missing = work_differs = 0
    for name, old in committed.items():
        job = new.get(name)
        if job is None:
            missing += 1
            print(f"missing: {name}")
            continue
        changed = [k for k in ANSWERS if answers(old.get(k)) != answers(job.get(k))]
        if changed:
            differ += 1
            print(f"answers differ: {name} ({', '.join(changed)})")
        work_differs += any(old.get(k) != job.get(k) for k in WORK)
    seconds = lambda jobs: sum(j.get("seconds") or 0 for j in jobs.values())
    print(f"seconds in the jobs: {seconds(committed):.0f} committed, {seconds(new):.0f} new")
    print(f"{len(committed)} jobs: {len(committed) - differ - missing} with equal answers, {differ} differ, "
          f"{missing} missing; work counts differ in {work_differs}")
    return 1 if differ or missing else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
