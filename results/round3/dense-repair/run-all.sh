#!/bin/bash
# Issue 29 on the dense setting, 1 run (seed 1) of easy, alpha, bugtrap: RSEC d = 0.16, then rsec repair at
# T = 1.1 and 1.05 (alpha also 1.2 and 1.3), evaluated raw and simplified on 150 queries. Sixth session's build.
set -e
for s in easy alpha bugtrap; do
  rsec generate -s $s --setting dense --seed 1 -q -o $s-dense.h5
  rsec sparsify $s-dense.h5 -o $s-d016.h5 --drift 0.16 --seed 1 -q
  for T in 1.1 1.05; do rsec repair $s-dense.h5 $s-d016.h5 -o $s-rep-$T.h5 -t $T -q; done
  rsec evaluate --original $s-dense.h5 --sparse $s-d016.h5 --sparse $s-rep-1.1.h5 --sparse $s-rep-1.05.h5 --seed 1 \
    --simplify --json $s-eval-none-1.1-1.05.json
done
for T in 1.2 1.3; do rsec repair alpha-dense.h5 alpha-d016.h5 -o alpha-rep-$T.h5 -t $T -q; done
rsec evaluate --original alpha-dense.h5 --sparse alpha-rep-1.2.h5 --sparse alpha-rep-1.3.h5 --seed 1 --simplify \
  --json alpha-eval-1.2-1.3.json
