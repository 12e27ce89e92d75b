#!/usr/bin/env bash
# Runs docs/PYTHON.md's example as written, in a scratch directory.
# Usage: docs_example_test.sh PYTHON.md MODULE_DIR PYTHON (the interpreter the module was built for)
set -euo pipefail
doc=$1
export PYTHONPATH=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
awk '/^```python$/{on=1; next} /^```$/{on=0} on' "$doc" > "$work/example.py"
[ -s "$work/example.py" ] || { echo "no python block in $doc"; exit 1; }
cd "$work"
"$3" example.py
test -s cubicles-rsec.h5
