#!/usr/bin/env bash
# Table I on OMPL.app's own scenes (the paper's), roadmaps by OMPL's PRMstar.
# The meshes are OMPL.app's (github.com/ompl/omplapp, resources/3D) and may
# not be redistributed, so they are not in this repository: pass a checkout.
# Usage: perf/experiments/omplapp_table1.sh OMPLAPP_CHECKOUT OUT [RUNS]   (results/omplapp: RUNS 5)
set -euo pipefail
rsec=$(cd "$(dirname "$0")/../.." && pwd)/build/apps/rsec
src=$1/resources/3D out=$2 runs=${3:-5}
mkdir -p "$out/omplapp"
cp "$src"/{cubicles,bugtrap,Easy,alpha-1.0}.cfg "$src"/{cubicles,bugtrap,Easy}_{env,robot}.dae \
  "$src"/alpha_env-1.0.dae "$src"/alpha_robot.dae "$out/omplapp/"
cd "$out"
"$rsec" batch --scenarios omplapp/cubicles.cfg omplapp/bugtrap.cfg omplapp/Easy.cfg omplapp/alpha-1.0.cfg \
  --generator ompl --runs "$runs" --methods rsec --drifts 0.04,0.08,0.16 --out .
