#!/bin/bash
cd /work/runs/repair2
R=/work/runs/rsec-r5  # main at 605ba2a
O=/work/runs/normal-ompl/roadmaps/cubicles-normal-ompl-run0.h5
for v in "r15:--repair-stretch 1.5" "r15-q500:--repair-stretch 1.5 --repair-queries 500" "r12-q500:--repair-stretch 1.2 --repair-queries 500"; do
  name=${v%%:*}; args=${v#*:}
  /usr/bin/time -f "%e s %M KB" $R sparsify $O -o cub-d016-$name.h5 -d 0.16 $args > cub-d016-$name.log 2>&1
done
$R evaluate --original $O --sparse ../repair/cub-d016.h5 --sparse ../repair/cub-d016-r12.h5 --sparse cub-d016-r15.h5 --sparse cub-d016-r15-q500.h5 --sparse cub-d016-r12-q500.h5 --simplify --json eval.json > eval.log 2>&1
