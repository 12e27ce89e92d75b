#!/bin/bash
# Issue 32 goal 2: at d = 0.16, simplified paths against the original's simplified paths, all four built-ins
# (OMPL-built 5,000-vertex roadmaps of run 0, round3/normal-ompl; the batch's seed 1)
cd /work/runs/simplified4
R=/work/runs/rsec-r7   # main at b1566dc
for s in easy cubicles bugtrap alpha; do
  O=/work/runs/normal-ompl/roadmaps/$s-normal-ompl-run0.h5
  [ -f $s-d016.h5 ] || $R sparsify $O -o $s-d016.h5 --drift 0.16 --seed 1 > $s-sparsify.log 2>&1
  $R evaluate --original $O --sparse $s-d016.h5 --seed 1 --simplify --json $s-eval.json > $s-eval.log 2>&1
done
echo done
