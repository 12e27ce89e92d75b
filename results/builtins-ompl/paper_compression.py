#!/usr/bin/env python3
"""The paper's Table I compression cells against the compression its own
vertex and edge cells give under its size, |G| = 6|V| + 3|E| (its footnote):
each cell printed, implied (the range its shares' rounding to 0.1 % allows),
and whether the two agree. Usage: results/builtins-ompl/paper_compression.py
"""
from side_by_side import DRIFTS, PAPER, PAPER_ORIGINAL


def size(vertices, edges):
    return 6 * vertices + 3 * edges


def implied(scenario, i, rounding=0.0):
    v, e = PAPER_ORIGINAL[scenario]
    shares = PAPER[scenario]
    return size(v, e) / size(v * (shares["vertices"][i] + rounding) / 100, e * (shares["edges"][i] + rounding) / 100)


def main():
    print("| scenario | d | printed | implied by its vertices and edges (rounding) | agree |\n|---|---|---|---|---|")
    for scenario in PAPER:
        for i, d in enumerate(DRIFTS):
            printed, low, high = PAPER[scenario]["compression"][i], implied(scenario, i, 0.05), implied(scenario, i, -0.05)
            agree = "yes" if low - 0.05 <= printed <= high + 0.05 else "**no**"
            print(f"| {scenario} | {d} | {printed} | {implied(scenario, i):.2f} ({low:.2f}–{high:.2f}) | {agree} |")


if __name__ == "__main__":
    main()
