#!/usr/bin/env bash
# rsec view in a real browser: headless Chromium opens the page, the page's
# own report (#status) must show every roadmap with its vertex and edge counts
# and no error, and a screenshot must be neither blank nor uniform.
set -euo pipefail
rsec=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
"$rsec" generate -q -s cubicles -n 500 -o "$work/prm.h5" > /dev/null
"$rsec" sparsify -q "$work/prm.h5" -o "$work/rsec.h5" --drift 0.08 > /dev/null
"$rsec" view -s cubicles "$work/prm.h5" "$work/rsec.h5" -o "$work/view.html"
# Software WebGL (no GPU here); root needs --no-sandbox.
browser=(chromium --headless --no-sandbox --disable-dev-shm-usage --use-angle=swiftshader --enable-unsafe-swiftshader
         --user-data-dir="$work/profile" --window-size=1000,700 --virtual-time-budget=15000)
"${browser[@]}" --dump-dom "file://$work/view.html" 2> "$work/chromium.log" > "$work/dom.html" ||
  fail "chromium: $(tail -5 "$work/chromium.log")"
status=$(sed -n 's|.*<pre id="status">\(.*\)</pre>.*|\1|p' "$work/dom.html" | sed 's/&quot;/"/g')
[ -n "$status" ] || fail "the page did not report (no #status): $(grep -o 'rsec view[^<]*' "$work/dom.html" | head -1)"
expect() {  # name vertices edges from rsec roadmap info
  local info
  info=$("$rsec" roadmap info "$1")
  echo "$(awk '$1 == "vertices" {print $2}' <<< "$info") $(awk '$1 == "edges" {sub(",", "", $2); print $2}' <<< "$info")"
}
read -r v0 e0 <<< "$(expect "$work/prm.h5")"
read -r v1 e1 <<< "$(expect "$work/rsec.h5")"
python3 - "$status" "$v0" "$e0" "$v1" "$e1" <<'PY' || fail "page reported $status"
import json, sys
s = json.loads(sys.argv[1])
want = [(int(sys.argv[2]), int(sys.argv[3])), (int(sys.argv[4]), int(sys.argv[5]))]
got = [(r["vertices"], r["edges"]) for r in s["roadmaps"]]
assert got == want, f"scene holds {got}, files hold {want}"
assert all(r["path"] for r in s["roadmaps"]), "a roadmap has no path to animate"
assert s["errors"] == [], f"errors: {s['errors']}"
print(f"scene: {got}, no errors")
PY
"${browser[@]}" --screenshot="$work/shot.png" "file://$work/view.html#show=1" 2>> "$work/chromium.log" > /dev/null ||
  fail "chromium screenshot: $(tail -5 "$work/chromium.log")"
python3 "$here/png_stats.py" "$work/shot.png" || fail "the screenshot is blank or uniform"
# A page that fails reports it: three.js replaced by a stand-in that logs an error and lacks the classes.
echo 'console.error("three.js stand-in"); window.THREE = {};' > "$work/bad.js"
"$rsec" view -s cubicles "$work/rsec.h5" --three-js "$work/bad.js" -o "$work/bad.html" > /dev/null
"${browser[@]}" --dump-dom "file://$work/bad.html" 2>> "$work/chromium.log" > "$work/bad-dom.html"
grep -q 'three.js stand-in' "$work/bad-dom.html" || fail "a logged error was not reported"
grep -q 'not a constructor' "$work/bad-dom.html" || fail "a thrown error was not reported"
# A robot arm: a scenario beside the built-in Panda's, whose goal its small roadmaps reach, drawn
# link by link along the answer (9 links with geometry).
data=$(cd "$here/../../data" && pwd)
sed -e "s|=\.\./robots|=$data/robots|" -e "s|^world=|world=$data/scenarios/|" -e "s|^name=.*|name=panda_near|" \
    -e "s|^goal=.*|goal=0.8 -0.4 0 -2.0 0 1.9 0.785|" "$data/scenarios/panda_shelf.cfg" > "$work/near.cfg"
"$rsec" generate -q -s "$work/near.cfg" -n 150 -o "$work/arm.h5" > /dev/null
"$rsec" sparsify -q "$work/arm.h5" -o "$work/arm-rsec.h5" --drift 0.16 > /dev/null
"$rsec" view -s "$work/near.cfg" "$work/arm.h5" "$work/arm-rsec.h5" -o "$work/arm.html"
"${browser[@]}" --dump-dom "file://$work/arm.html" 2>> "$work/chromium.log" > "$work/arm-dom.html"
status=$(sed -n 's|.*<pre id="status">\(.*\)</pre>.*|\1|p' "$work/arm-dom.html" | sed 's/&quot;/"/g')
read -r v0 e0 <<< "$(expect "$work/arm.h5")"
read -r v1 e1 <<< "$(expect "$work/arm-rsec.h5")"
python3 - "$status" "$v0" "$e0" "$v1" "$e1" <<'PY' || fail "the arm's page reported $status"
import json, sys
s = json.loads(sys.argv[1])
want = [(int(sys.argv[2]), int(sys.argv[3])), (int(sys.argv[4]), int(sys.argv[5]))]
got = [(r["vertices"], r["edges"]) for r in s["roadmaps"]]
assert got == want, f"scene holds {got}, files hold {want}"
assert all(r["path"] and r["links"] == 9 for r in s["roadmaps"]), "an arm is not animated link by link"
assert s["errors"] == [], f"errors: {s['errors']}"
print(f"arm scene: {got}, 9 links, no errors")
PY
"${browser[@]}" --screenshot="$work/arm.png" "file://$work/arm.html#show=1" 2>> "$work/chromium.log" > /dev/null ||
  fail "chromium screenshot of the arm: $(tail -5 "$work/chromium.log")"
python3 "$here/png_stats.py" "$work/arm.png" || fail "the arm's screenshot is blank or uniform"
echo PASS
