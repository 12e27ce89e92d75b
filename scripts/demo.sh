#!/usr/bin/env bash
# The main job on a built-in scenario: installs what is missing, builds, then
# runs the paper's experiment in its quick setting on that scenario (PRM*,
# RSEC over the drift bounds, SPANNER over k, evaluation), writing tables and
# plots to out/quick-SCENARIO/.
# Usage: scripts/demo.sh [SCENARIO]   (default: cubicles)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scenario=${1:-cubicles}
"$root/scripts/build.sh" "$root/build"
rsec="$root/build/apps/rsec"
"$rsec" scenario info "$scenario"
"$rsec" batch --quick --scenarios "$scenario" --out "out/quick-$scenario"
echo "tables: out/quick-$scenario/tables.md, plots: out/quick-$scenario/plots/"
