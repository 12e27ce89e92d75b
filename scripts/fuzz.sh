#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS: scripts/fuzz.sh TARGET SECONDS [--no-build],
# with TARGET scenario (.cfg and meshes), roadmap (HDF5 roadmaps), archive
# (OMPL PlannerDataStorage import) or graphml (GraphML import);
# `scripts/fuzz.sh build` builds every target (clang, ASan + UBSan) in
# build-fuzz/, which a run does first unless told --no-build (for runs side
# by side). Starts from the committed corpus (tests/fuzz/corpus/TARGET) and
# fails on any crash, leak, input slower than 5 s or using more than 2 GB
# (1 GB for the importers; assimp's own leak on malformed meshes is
# suppressed: .ci/lsan.supp); the failing input is left in
# build-fuzz/artifacts/ (add it to the corpus and to a regression test).
# New inputs it finds go to build-fuzz/corpus-TARGET, never to the committed one.
set -euo pipefail
cd "$(dirname "$0")/.."

targets="scenario roadmap archive graphml scene request"
usage="usage: scripts/fuzz.sh ${targets// /|} SECONDS [--no-build], or scripts/fuzz.sh build"
target=${1:?$usage}
build() {
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DRSEC_MPI=OFF -DRSEC_FUZZ=ON >/dev/null
  cmake --build build-fuzz --target "$@" -j "$(nproc)" >/dev/null
}
if [ "$target" = build ]; then
  build $(printf 'fuzz_%s ' $targets)
  exit 0
fi
seconds=${2:?$usage}
case " $targets " in *" $target "*) ;; *) echo "fuzz.sh: unknown target '$target' ($usage)" >&2; exit 2 ;; esac
[ "${3:-}" = --no-build ] || build "fuzz_$target"
rss_mb=2048
case "$target" in archive|graphml) rss_mb=1024 ;; esac

work=build-fuzz/corpus-$target
mkdir -p "$work" build-fuzz/artifacts
echo "fuzz.sh: fuzz_$target for ${seconds} s" >&2
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp \
  "build-fuzz/tests/fuzz/fuzz_$target" "$work" "tests/fuzz/corpus/$target" \
  -max_total_time="$seconds" -timeout=5 -rss_limit_mb=$rss_mb -print_final_stats=1 \
  -artifact_prefix=build-fuzz/artifacts/ 2>build-fuzz/fuzz-$target.log || {
    tail -60 "build-fuzz/fuzz-$target.log" >&2
    echo "fuzz.sh: fuzz_$target FAILED (input in build-fuzz/artifacts/)" >&2
    exit 1
  }
grep -E "^stat::number_of_executed_units|^Done" "build-fuzz/fuzz-$target.log" >&2 || true
echo "fuzz.sh: fuzz_$target clean" >&2
