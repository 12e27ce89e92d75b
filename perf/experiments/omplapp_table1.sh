#!/usr/bin/env bash
# Table I on OMPL.app's own scenes (the paper's), roadmaps by OMPL's PRMstar.
# The meshes are OMPL.app's (github.com/ompl/omplapp, resources/3D) and may
# not be redistributed, so they are not in this repository: pass a checkout.
# Usage: perf/experiments/omplapp_table1.sh OMPLAPP_CHECKOUT OUT [RUNS] [SPLIT] [SCENES...]
#   RUNS: 5 (results/omplapp, results/phase-split).
#   SPLIT: `checks` (one batch of every scene under --generator ompl's default
#   phase budgets, 3 growth checks per expansion check: results/omplapp),
#   `timed` (a batch per scene, its expansion budget set so that it makes the
#   growth checks per expansion check OMPL's timed solve() made there,
#   results/phase-split/omplapp-ratios.md: results/phase-split/omplapp-SCENE)
#   or `matched` (a batch per scene, its budget bringing the originals' mean
#   degree near the paper's: results/phase-split/matched-SCENE).
#   SCENES: cubicles bugtrap Easy alpha-1.0 (all four unless named).
set -euo pipefail
rsec=$(cd "$(dirname "$0")/../.." && pwd)/build/apps/rsec
src=$1/resources/3D out=$2 runs=${3:-5} split=${4:-checks}
shift $(($# < 4 ? $# : 4))
scenes=("$@")
((${#scenes[@]})) || scenes=(cubicles bugtrap Easy alpha-1.0)
# 60,000 growth checks (the default) over a timed ratio the ratios file
# records (Easy 5.0, cubicles 4.25, bugtrap 9.7, alpha 12.2), or over the
# ratio that brings the originals near the paper's degree (Table I's
# original column: 19.5, 18.1, 26.4, 24.7).
declare -A timed=([cubicles]=14100 [bugtrap]=6200 [Easy]=12000 [alpha-1.0]=4900)
declare -A matched=([cubicles]=30000 [bugtrap]=11100 [Easy]=30000 [alpha-1.0]=7600)
case $split in checks | timed | matched) ;; *) echo "SPLIT: checks, timed or matched, not '$split'" >&2; exit 2 ;; esac
mkdir -p "$out/omplapp"
cp "$src"/{cubicles,bugtrap,Easy,alpha-1.0}.cfg "$src"/{cubicles,bugtrap,Easy}_{env,robot}.dae \
  "$src"/alpha_env-1.0.dae "$src"/alpha_robot.dae "$out/omplapp/"
cd "$out"
scenes=("${scenes[@]/#/omplapp/}")
batch=(batch --generator ompl --runs "$runs" --methods rsec --drifts 0.04,0.08,0.16)
if [[ $split == checks ]]; then
  "$rsec" "${batch[@]}" --scenarios "${scenes[@]/%/.cfg}" --out .
  exit
fi
declare -n budget=$split
prefix=${split/timed/omplapp}
for scene in "${scenes[@]}"; do
  name=${scene#omplapp/}
  "$rsec" "${batch[@]}" --scenarios "$scene.cfg" --expansion-checks "${budget[$name]}" --out "$prefix-${name%-1.0}"
done
