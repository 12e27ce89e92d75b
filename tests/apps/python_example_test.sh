#!/usr/bin/env bash
# The h5py example of docs/FORMAT.md, run as it is written there on a
# generated and a sparsified roadmap; its figures must match rsec's own.
set -euo pipefail
rsec=$1 format=$2
# Debian's interpreter, which sees python3-h5py and python3-scipy (a python3
# earlier on PATH, e.g. pyenv's, may not).
python=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
awk '/<!-- python-example -->/ {on = 1; next} on && /^```python/ {next} on && /^```/ {exit} on' "$format" > "$work/example.py"
[ -s "$work/example.py" ] || { echo "FAIL: no python example in $format" >&2; exit 1; }
"$rsec" generate -q -s easy -n 300 -o "$work/prm.h5" > /dev/null
"$rsec" sparsify -q "$work/prm.h5" -o "$work/rsec.h5" --drift 0.08 > /dev/null
for f in prm rsec; do
  out=$("$python" "$work/example.py" "$work/$f.h5")
  echo "$out"
  info=$("$rsec" roadmap info "$work/$f.h5")
  vertices=$(awk '$1 == "vertices" {print $2}' <<< "$info")
  edges=$(awk '$1 == "edges" {sub(",", "", $2); print $2}' <<< "$info")
  components=$(awk '$1 == "edges" {print $6}' <<< "$info")
  grep -q "$vertices vertices, $edges edges, $components components, 300 originals" <<< "$out" ||
    { echo "FAIL: example says '$out'; rsec roadmap info says $vertices vertices, $edges edges, $components components" >&2; exit 1; }
done
echo PASS
