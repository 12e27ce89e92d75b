#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs ctest.
# Usage: scripts/test.sh [BUILD_DIR [extra cmake arguments...]]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
"$root/scripts/build.sh" "$@"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" ${RSEC_CTEST_ARGS:-}
