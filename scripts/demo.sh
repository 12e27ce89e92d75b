#!/usr/bin/env bash
# The main job on a built-in scenario: installs what is missing, builds, then
# generates a PRM* roadmap of cubicles, sparsifies it with RSEC, and checks it.
# Usage: scripts/demo.sh [SCENARIO]   (default: cubicles; output in ./out/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scenario=${1:-cubicles}
"$root/scripts/build.sh" "$root/build"
rsec="$root/build/apps/rsec"
mkdir -p out
"$rsec" scenario info "$scenario"
"$rsec" generate --scenario "$scenario" --preset quick --seed 1 -o "out/$scenario-quick.h5"
"$rsec" sparsify "out/$scenario-quick.h5" -o "out/$scenario-rsec.h5" --drift 0.1 --seed 1
"$rsec" roadmap check "out/$scenario-rsec.h5"
