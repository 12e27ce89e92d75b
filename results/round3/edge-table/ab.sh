#!/bin/bash
# Full dense cubicles d = 0.16 job, old (HEAD 9f58e0c) and new (flat edge table), alternating.
cd /work/runs/prof
for b in old new old new; do
  /usr/bin/time -f "$b %e s %P %M KB" ./rsec-$b sparsify cubicles-dense-run0.h5 -o full-$b.h5 --drift 0.16 --seed 1 2>&1 | grep -v "^contracting"
done
