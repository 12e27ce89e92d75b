#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS: scripts/fuzz.sh TARGET SECONDS, with
# TARGET scenario (.cfg and meshes), roadmap (HDF5 roadmaps), archive (OMPL
# PlannerDataStorage import) or graphml (GraphML import).
# Builds it first (clang, ASan + UBSan) in build-fuzz/. Starts from the
# committed corpus (tests/fuzz/corpus/TARGET) and fails on any crash, leak,
# input slower than 5 s or using more than 2 GB (assimp's own leak on
# malformed meshes is suppressed: .ci/lsan.supp); the failing input is left in
# build-fuzz/artifacts/ (add it to the corpus and to a regression test).
# New inputs it finds go to build-fuzz/corpus-TARGET, never to the committed one.
set -euo pipefail
cd "$(dirname "$0")/.."

usage="usage: scripts/fuzz.sh scenario|roadmap|archive|graphml SECONDS"
target=${1:?$usage}
seconds=${2:?$usage}
case "$target" in scenario|roadmap|archive|graphml) ;; *) echo "fuzz.sh: unknown target '$target' ($usage)" >&2; exit 2 ;; esac

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRSEC_MPI=OFF \
  -DRSEC_FUZZ=ON >/dev/null
cmake --build build-fuzz --target "fuzz_$target" -j "$(nproc)" >/dev/null

work=build-fuzz/corpus-$target
mkdir -p "$work" build-fuzz/artifacts
echo "fuzz.sh: fuzz_$target for ${seconds} s" >&2
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp \
  "build-fuzz/tests/fuzz/fuzz_$target" "$work" "tests/fuzz/corpus/$target" \
  -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix=build-fuzz/artifacts/ 2>build-fuzz/fuzz-$target.log || {
    tail -60 "build-fuzz/fuzz-$target.log" >&2
    echo "fuzz.sh: fuzz_$target FAILED (input in build-fuzz/artifacts/)" >&2
    exit 1
  }
grep -E "^stat::number_of_executed_units|^Done" "build-fuzz/fuzz-$target.log" >&2 || true
echo "fuzz.sh: fuzz_$target clean" >&2
