#!/usr/bin/env bash
# Side by side with an earlier revision, in one run: builds REV in a git
# worktree, then times `rsec sparsify` of the same roadmap at the same drift
# bounds with both builds, alternating, and prints the ratios.
# Usage: perf/compare_revisions.sh REV ROADMAP.h5 DRIFT [DRIFT...]
#   e.g. perf/compare_revisions.sh d0e7adb cubicles-dense.h5 0.01 0.16
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rev=${1:?revision}; roadmap=${2:?roadmap}; shift 2
[ $# -gt 0 ] || { echo "usage: $0 REV ROADMAP.h5 DRIFT [DRIFT...]" >&2; exit 2; }
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/src" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git -C "$root" worktree add --detach "$work/src" "$rev" >/dev/null
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DRSEC_BUILD_PERF=OFF >/dev/null
cmake --build "$work/build" -j"$(nproc)" --target rsec >/dev/null
"$root/scripts/build.sh" "$root/build" >/dev/null
seconds() {  # BIN DRIFT -> wall seconds of one sparsification
  local start=$SECONDS
  "$1" sparsify "$roadmap" -o "$work/out.h5" --drift "$2" -q >/dev/null
  echo $((SECONDS - start))
}
printf "%-8s %10s %10s %8s\n" drift "$rev s" "HEAD s" ratio
for d in "$@"; do
  old=$(seconds "$work/build/apps/rsec" "$d")
  new=$(seconds "$root/build/apps/rsec" "$d")
  awk -v d="$d" -v o="$old" -v n="$new" 'BEGIN { printf "%-8s %10d %10d %8.2f\n", d, o, n, o / (n > 0 ? n : 1) }'
done
