#!/usr/bin/env bash
# Wall time of PRM* (5,000 vertices, 2 threads) per certificate mode, for one
# or two builds side by side, seeds 1-3 interleaved so that drift on a shared
# machine hits every variant alike.
# Usage: perf/certificate_modes.sh SCENARIO... ; variants from VARIANTS, each
#   BINARY:MODE (default: build/apps/rsec with on, off and auto).
set -euo pipefail
default=build/apps/rsec
variants=${VARIANTS:-"$default:on $default:off $default:auto"}
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
for scenario in "$@"; do
  for seed in 1 2 3; do
    for v in $variants; do
      start=$(date +%s.%N)
      "${v%:*}" generate -q -s "$scenario" -n 5000 --seed "$seed" --threads 2 --certificates "${v##*:}" -o "$out/g.h5" >/dev/null
      printf '%s seed %d %s %.2f s\n' "$scenario" "$seed" "$v" "$(echo "$(date +%s.%N) - $start" | bc)"
    done
  done
done
