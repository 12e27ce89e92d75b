#!/usr/bin/env bash
# Installs what is missing, then configures and builds rsec.
# Usage: scripts/build.sh [BUILD_DIR [extra cmake arguments...]]
# RSEC_BUILD_TARGETS="a b" builds only those targets (CI's ThreadSanitizer
# stage needs only the parallel tests).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
shift || true
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j"$(nproc)" ${RSEC_BUILD_TARGETS:+--target $RSEC_BUILD_TARGETS}
