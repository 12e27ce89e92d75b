#!/bin/bash
# Issue 28, item 5: what moves paths at large drift on OMPL-built roadmaps (cubicles, runs 0-2, 5,000 vertices)
cd /work/runs/large-drift
R=/work/runs/rsec-r7   # main at b1566dc (the roadmaps: results/round3/normal-ompl runs 0-2)
for r in 0 1 2; do
  O=/work/runs/normal-ompl/roadmaps/cubicles-normal-ompl-run$r.h5
  seed=$((r + 1))
  for d in 0.08 0.16; do
    for v in "random-deg_sum:--point random --heuristic deg_sum" "midpoint-deg_sum:--point midpoint --heuristic deg_sum" \
             "random-fifo:--point random --heuristic fifo" "random-compressibility:--point random --heuristic compressibility"; do
      name=${v%%:*}; args=${v#*:}
      [ -f run$r-d$d-$name.h5 ] || $R sparsify $O -o run$r-d$d-$name.h5 --drift $d --seed $seed $args > run$r-d$d-$name.log 2>&1
    done
  done
  sp=""; for f in run$r-d*.h5; do sp="$sp --sparse $f"; done
  for k in 0 28 200; do
    $R evaluate --original $O $sp --seed $seed --query-k $k --json eval-run$r-k$k.json > eval-run$r-k$k.log 2>&1
  done
done
echo done
