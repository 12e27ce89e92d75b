#!/bin/bash
# A joint-space roadmap built by OMPL's og::PRMstar on the Panda (rsec generate --generator ompl), stored by OMPL's
# PlannerDataStorage (rsec export --ompl), imported (rsec import --ompl),
# sparsified by RSEC, evaluated against the imported original, and exported
# again for OMPL (tests/apps/ompl_interop_test.cpp solves with such a file).
# Usage: perf/experiments/arm_ompl_import.sh [VERTICES] [RUNS] [DRIFTS...]   (from the repository root;
# results/arm/ompl-import: 1000 5)
set -euo pipefail
n=${1:-1000}; runs=${2:-5}; shift 2 || true
drifts=("${@:-0.16 0.32}"); drifts=(${drifts[@]})
rsec=${RSEC:-build/apps/rsec}
out=${OUT:-/tmp/ompl-import}
mkdir -p "$out"
for ((r = ${FIRST:-1}; r <= runs; r++)); do
  d="$out/n$n-seed$r"; mkdir -p "$d"
  "$rsec" generate -q -s panda_shelf --generator ompl -n "$n" --seed "$r" -o "$d/built.h5"
  "$rsec" export "$d/built.h5" --ompl "$d/prmstar.ompl"
  "$rsec" import --ompl "$d/prmstar.ompl" -s panda_shelf -o "$d/imported.h5"
  sparse=()
  for drift in "${drifts[@]}"; do
    "$rsec" sparsify -q "$d/imported.h5" -m rsec --drift "$drift" --seed "$r" -o "$d/rsec-$drift.h5"
    "$rsec" export "$d/rsec-$drift.h5" --ompl "$d/rsec-$drift.ompl" --largest-component
    sparse+=(--sparse "$d/rsec-$drift.h5")
  done
  "$rsec" evaluate --original "$d/imported.h5" "${sparse[@]}" --seed "$r" --json "$d/evaluation.json"
done
