#!/usr/bin/env bash
# The two costliest dense jobs, alone on the machine at 2 threads, alternated:
# RSEC at d = 0.16 on dense run 4's cubicles and bugtrap roadmaps (as the
# batch built them: rsec batch --setting dense --runs 5, roadmaps/).
# Usage: ab.sh ROADMAPS_DIR RSEC_BINARY > ab.log
set -euo pipefail
dir=$1 rsec=$2 out=$(mktemp -d)
for rep in 1 2; do
  for s in cubicles bugtrap; do
    echo "== $s d=0.16 repetition $rep $(date -u +%T)"
    /usr/bin/time -f "wall %e s, cpu %P, peak rss %M kB" \
      "$rsec" sparsify -q "$dir/$s-dense-run4.h5" -o "$out/$s.h5" --drift 0.16 --seed 1 2>&1
  done
done
rm -rf "$out"
