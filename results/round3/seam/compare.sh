#!/bin/bash
# SE(3) before and after the state-space seam: `rsec sparsify` of one
# roadmap by two builds, alternating, 3 repetitions at two drift bounds.
# Usage: compare.sh OLD_RSEC NEW_RSEC ROADMAP.h5 OUTDIR
#   (here: 2c9cb14's build, the seam's, a normal cubicles roadmap:
#    rsec generate -s cubicles --setting normal --seed 1 -o cub-normal.h5)
set -euo pipefail
old=$1 new=$2 roadmap=$3 out=$4
for rep in 1 2 3; do
  for d in 0.16 0.04; do
    for which in old new; do
      bin=$old; [ "$which" = new ] && bin=$new
      s=$(date +%s.%N)
      "$bin" sparsify "$roadmap" -o "$out/out-$which-$d.h5" --drift "$d" -q > "$out/out-$which-$d.txt"
      e=$(date +%s.%N)
      echo "$rep $d $which $(echo "$e - $s" | bc)"
    done
  done
done
