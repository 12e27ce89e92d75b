#!/bin/bash
# Issue 29, dense: runs 3 and 4 (originals rsec generate --setting dense --seed 1+run), RSEC d=0.16 and
# rsec repair at the per-scenario bound of runs 0-2 (easy 1.1, cubicles 1.05, bugtrap 1.1, alpha 1.2),
# evaluated raw and simplified on 150 queries (seed 1 + run). Seventh session, the sixth session's build.
R=${R:-rsec}
for job in easy:3:1.1 bugtrap:3:1.1 alpha:3:1.2 cubicles:4:1.05 easy:4:1.1 bugtrap:4:1.1 alpha:4:1.2; do
  IFS=: read s r T <<< "$job"; seed=$((1 + r)); b=$s-run$r; O=$b-dense.h5
  [ -f $O ] || $R generate -s $s --setting dense --seed $seed -q -o $O > $b-generate.log 2>&1
  [ -f $b-d016.h5 ] || $R sparsify $O -o $b-d016.h5 --drift 0.16 --seed $seed -q > $b-sparsify.log 2>&1
  $R repair $O $b-d016.h5 -o $b-rep-$T.h5 -t $T -q > $b-repair-$T.log 2>&1
  $R evaluate --original $O --sparse $b-d016.h5 --sparse $b-rep-$T.h5 --seed $seed --simplify --json $b-eval.json > $b-eval.log 2>&1
  echo "$(date +%T) $b done"
done
