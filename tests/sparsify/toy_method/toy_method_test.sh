#!/usr/bin/env bash
# The toy method (toy_method.cpp) through the command line built with it:
# sparsify, roadmap info, evaluate, the batch with its tables; then through
# the Python module built with it, when there is one.
# Usage: toy_method_test.sh RSEC_WITH_TOY [PYTHON_MODULE_DIR]
set -euo pipefail
rsec=$1
pydir=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# refused PATTERN COMMAND...: the command exits 2 saying PATTERN.
refused() {
  local pattern=$1 out code=0
  shift
  out=$("$@" 2>&1) || code=$?
  [[ $code == 2 ]] && grep -q -- "$pattern" <<<"$out" || fail "$* (exit $code): $out"
}

"$rsec" generate -s easy -n 300 -o "$work/a.h5" -q >/dev/null
out=$("$rsec" sparsify "$work/a.h5" -o "$work/t.h5" -m longest_dropped --share 0.6 -q)
echo "$out"
grep -q "with longest_dropped (share 0.6)" <<<"$out" || fail "sparsify's summary"
grep -q "dropped_edges [1-9]" <<<"$out" || fail "the method's figures"
refused "share: 2.0 is outside (0, 1]" "$rsec" sparsify "$work/a.h5" -o "$work/u.h5" -m longest_dropped --share 2
refused "not by the longest_dropped method" "$rsec" sparsify "$work/a.h5" -o "$work/u.h5" -m longest_dropped -d 0.1
[[ ! -e $work/u.h5 ]] || fail "a refused run wrote its output"
"$rsec" sparsify --help | grep -q "Options of longest_dropped" || fail "its option group in --help"
"$rsec" roadmap info "$work/t.h5" | grep -q "longest_dropped" || fail "roadmap info"
"$rsec" evaluate --original "$work/a.h5" --sparse "$work/t.h5" --queries 20 --connectivity 50 --json "$work/e.json" >/dev/null
grep -q '"compression"' "$work/e.json" || fail "evaluate"

"$rsec" batch --quick --scenarios easy --runs 1 --vertices 300 --queries 10 --connectivity 50 \
  --methods longest_dropped --out "$work/batch" >"$work/batch.log" 2>&1 || { cat "$work/batch.log"; fail "batch"; }
job="$work/batch/quick-n300/jobs/easy-run0-longest_dropped.json"
[[ -f $job ]] || { ls "$work/batch/quick-n300/jobs"; fail "the batch's job file"; }
grep -q '"dropped_edges"' "$job" || fail "the job's figures"
grep -q "| easy | longest_dropped |" "$work/batch/tables.md" || fail "the methods table's row"

if [[ -n $pydir ]]; then
  PYTHONPATH="$pydir" /usr/bin/python3 - <<'PY'
import rsec
original = rsec.generate("easy", vertices=200)
sparse = rsec.sparsify(original, method="longest_dropped", share=0.5)
assert sparse.generator == "longest_dropped", sparse.generator
assert sparse.edge_count < original.edge_count
assert sparse.parameters["share"] == 0.5, sparse.parameters
report = rsec.evaluate(original, sparse, queries=10, connectivity=20)
assert report["comparison"]["compression"] > 1, report
try:
    rsec.sparsify(original, method="longest_dropped", drift=0.1)
    raise SystemExit("drift was taken")
except rsec.SettingsError as e:
    assert "no such parameter" in str(e), e
print("python: longest_dropped", sparse)
PY
fi
echo "toy method: through sparsify, evaluate, batch${pydir:+ and Python}"
