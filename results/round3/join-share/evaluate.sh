#!/bin/bash
# The evaluations of run.sh again (the sparse files kept), e.g. after a change to rsec evaluate.
set -e
dir=$1
for pair in ${PAIRS:-cubicles:1.05 bugtrap:1.1 easy:1.1 alpha:1.2}; do
  s=${pair%:*} T=${pair#*:}
  rsec evaluate --original "$dir/$s-dense-run0.h5" --sparse "$s-d016.h5" --sparse "$s-rep-$T.h5" --seed 1 --json "$s-eval.json"
done
python3 table.py *-eval.json
