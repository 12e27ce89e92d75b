#!/bin/bash
# Issue 29, what stands in the way of the raw average: how much of a sparse
# path's excess length lies in its two joining motions (evaluate's
# join_excess_share and each query's original_join / sparse_join). Dense
# roadmaps of the dense batch's run 0 (rsec generate -s S --setting dense --seed 1),
# RSEC d = 0.16 seed 1, then rsec repair at the bounds of the five-run table.
# Usage: run.sh ROADMAP_DIR   (ROADMAP_DIR holds S-dense-run0.h5, as the batch writes them)
set -e
dir=$1
for pair in ${PAIRS:-cubicles:1.05 bugtrap:1.1 easy:1.1 alpha:1.2}; do
  s=${pair%:*} T=${pair#*:}
  /usr/bin/time -f "$s d=0.16: %e s wall, %M KB peak RSS, %P CPU" rsec sparsify "$dir/$s-dense-run0.h5" -o "$s-d016.h5" --drift 0.16 --seed 1 2>&1 | tail -2
  rsec repair "$dir/$s-dense-run0.h5" "$s-d016.h5" -o "$s-rep-$T.h5" --repair-stretch "$T"
  rsec evaluate --original "$dir/$s-dense-run0.h5" --sparse "$s-d016.h5" --sparse "$s-rep-$T.h5" --seed 1 --json "$s-eval.json"
done
python3 table.py *-eval.json
