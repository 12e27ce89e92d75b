#!/bin/bash
# Issue 29, dense: more runs (originals generated as rsec generate --setting dense --seed 1+run), RSEC d=0.16, rsec repair at the per-scenario bound

R=rsec
DENSE_ROADMAPS=${DENSE_ROADMAPS:-dense-5runs/roadmaps}  # run-more.sh's originals
for job in cubicles:1:1.05 easy:1:1.1 alpha:2:1.3 cubicles:3:1.05; do
  IFS=: read s r T <<< "$job"; seed=$((1 + r)); b=$s-run$r; O=$b-dense.h5
  [ -f $O ] || $R generate -s $s --setting dense --seed $seed -q -o $O > $b-generate.log 2>&1
  [ -f $b-d016.h5 ] || $R sparsify $O -o $b-d016.h5 --drift 0.16 --seed $seed -q > $b-sparsify.log 2>&1
  $R repair $O $b-d016.h5 -o $b-rep-$T.h5 -t $T -q > $b-repair-$T.log 2>&1
  $R evaluate --original $O --sparse $b-d016.h5 --sparse $b-rep-$T.h5 --seed $seed --simplify --json $b-eval.json > $b-eval.log 2>&1
done
# and alpha at T = 1.2 on runs 1 and 2:
rsec repair $DENSE_ROADMAPS/alpha-dense-run1.h5 alpha-run1-d016.h5 -o alpha-run1-rep-1.2.h5 -t 1.2 -q
rsec evaluate --original $DENSE_ROADMAPS/alpha-dense-run1.h5 --sparse alpha-run1-rep-1.2.h5 --seed 2 --simplify --json alpha-run1-eval-1.2.json
rsec repair alpha-run2-dense.h5 alpha-run2-d016.h5 -o alpha-run2-rep-1.2.h5 -t 1.2 -q
rsec evaluate --original alpha-run2-dense.h5 --sparse alpha-run2-rep-1.2.h5 --seed 3 --simplify --json alpha-run2-eval-1.2.json
