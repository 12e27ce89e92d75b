#!/bin/bash
cd /work/runs/repair
R=/work/runs/rsec-r3c
O=/work/runs/normal-ompl/roadmaps/cubicles-normal-ompl-run0.h5
/usr/bin/time -f "%e s %M KB" $R sparsify $O -o cub-d016.h5 -d 0.16 > cub-d016.log 2>&1
/usr/bin/time -f "%e s %M KB" $R sparsify $O -o cub-d016-r12.h5 -d 0.16 --repair-stretch 1.2 > cub-d016-r12.log 2>&1
$R evaluate --original $O --sparse cub-d016.h5 --sparse cub-d016-r12.h5 --simplify --json eval.json > eval.log 2>&1
