#!/bin/bash
# Issue 29 item 4 on the dense setting: RSEC d = 0.16, then the global repair at several bounds on the same
# contraction (rsec repair), each evaluated raw and simplified on 150 queries (seed 1). Sixth session's build.
set -e
rsec generate -s cubicles --setting dense --seed 1 -o cubicles-dense.h5
rsec sparsify cubicles-dense.h5 -o cub-d016.h5 --drift 0.16 --seed 1
# (sparsify ... --repair-stretch 1.2 and 1.05 were also run whole: the same counts as rsec repair gives)
for T in 1.2 1.1 1.05 1.02; do rsec repair cubicles-dense.h5 cub-d016.h5 -o rep-$T.h5 --repair-stretch $T; done
rsec repair cubicles-dense.h5 cub-d016.h5 -o rep-1.05-q500.h5 --repair-stretch 1.05 --repair-queries 500
rsec evaluate --original cubicles-dense.h5 --sparse cub-d016.h5 --sparse rep-1.2.h5 --seed 1 --simplify --json eval-none-and-1.2.json
rsec evaluate --original cubicles-dense.h5 --sparse rep-1.05.h5 --seed 1 --simplify --json eval-1.05.json
rsec evaluate --original cubicles-dense.h5 --sparse rep-1.1.h5 --sparse rep-1.02.h5 --sparse rep-1.05-q500.h5 --seed 1 --simplify --json eval-1.1-1.02-1.05q500.json
