#!/bin/bash
# Issue 29, dense: more runs of RSEC d=0.16 + rsec repair (T = 1.1, 1.3), on the dense batch's own roadmaps (run r: seed 1 + r)
# DENSE_ROADMAPS: the dense batch's cached originals (rsec batch --setting dense: OUT/roadmaps)
DENSE_ROADMAPS=${DENSE_ROADMAPS:-dense-5runs/roadmaps}
R=rsec
for job in alpha:1 bugtrap:1 cubicles:2 easy:2 bugtrap:2; do
  s=${job%:*}; r=${job#*:}; seed=$((1 + r)); O=$DENSE_ROADMAPS/$s-dense-run$r.h5; b=$s-run$r
  [ -f $b-d016.h5 ] || $R sparsify $O -o $b-d016.h5 --drift 0.16 --seed $seed -q > $b-sparsify.log 2>&1
  for T in 1.1 1.3; do $R repair $O $b-d016.h5 -o $b-rep-$T.h5 -t $T -q > $b-repair-$T.log 2>&1; done
  $R evaluate --original $O --sparse $b-d016.h5 --sparse $b-rep-1.1.h5 --sparse $b-rep-1.3.h5 --seed $seed --simplify --json $b-eval.json > $b-eval.log 2>&1
done
echo done
# and cubicles run 2 at T = 1.05:
rsec repair $DENSE_ROADMAPS/cubicles-dense-run2.h5 cubicles-run2-d016.h5 -o cubicles-run2-rep-1.05.h5 -t 1.05 -q
rsec evaluate --original $DENSE_ROADMAPS/cubicles-dense-run2.h5 --sparse cubicles-run2-rep-1.05.h5 --seed 3 --simplify --json cubicles-run2-eval-1.05.json
