#!/usr/bin/env bash
# What RSEC costs as the roadmap grows: rsec's PRM* on a scenario
# at each size with the normal k (PRM*'s, from the size) and a fixed k, then
# RSEC at each drift bound; one line per job (wall time, collision checks,
# attempts, peak RSS), then the fitted exponent of time in |E| per k and drift.
# Usage: perf/cost_curve.sh OUT_DIR [SCENARIO [SIZES [KS [DRIFTS]]]]
#   defaults: cubicles, "2500 5000 10000 20000 40000", "normal 110", "0.04 0.16"
set -euo pipefail
out=$1 scenario=${2:-cubicles} sizes=${3:-"2500 5000 10000 20000 40000"} ks=${4:-"normal 110"}
drifts=${5:-"0.04 0.16"}
rsec=${RSEC:-build/apps/rsec}
mkdir -p "$out"
table=$out/cost-curve.tsv
echo -e "k\tvertices\tedges\tdrift\tseconds\tcollision_checks\tattempts\tpeak_rss_mb\tcompression" > "$table"
for k in $ks; do
  for n in $sizes; do
    roadmap=$out/$scenario-$n-k$k.h5
    kflag=(); [ "$k" = normal ] || kflag=(--k "$k")
    [ -f "$roadmap" ] || "$rsec" generate -q -s "$scenario" -n "$n" "${kflag[@]}" --seed 1 -o "$roadmap" >/dev/null
    for d in $drifts; do
      log=$out/sparsify-$n-k$k-d$d.log
      /usr/bin/time -f "peak_rss_kb %M" "$rsec" sparsify "$roadmap" --drift "$d" --seed 1 -q -o "$out/sparse.h5" > "$log" 2>&1
      python3 - "$log" "$k" "$d" >> "$table" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
grab = lambda pattern: re.search(pattern, text).group(1)
print("\t".join([sys.argv[2], grab(r"\|V\| (\d+) ->"), grab(r"\|E\| (\d+) ->"), sys.argv[3],
                 grab(r"compression [\d.]+, ([\d.]+) s"), grab(r"(\d+) collision checks"), grab(r"(\d+) attempts,"),
                 "%.0f" % (int(grab(r"peak_rss_kb (\d+)")) / 1024), grab(r"compression ([\d.]+),")]))
PY
      tail -1 "$table"
    done
  done
done
rm -f "$out/sparse.h5"
python3 - "$table" <<'PY'
import csv, math, sys
from collections import defaultdict

def fit(points):  # least squares of log y on log x: y = a x^b
    xs, ys = [math.log(x) for x, _ in points], [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return math.exp(my - b * mx), b

series = defaultdict(list)
for r in csv.DictReader(open(sys.argv[1]), delimiter="\t"):
    series[r["k"], r["drift"]].append(r)
print("fitted power laws (log-log least squares), and what they predict at 100,000 vertices:")
for (k, d), rows in sorted(series.items()):
    if len(rows) < 2: continue
    num = lambda r, f: float(r[f])
    ae, be = fit([(num(r, "vertices"), num(r, "edges")) for r in rows])
    at, bt = fit([(num(r, "edges"), num(r, "seconds")) for r in rows])
    am, bm = fit([(num(r, "edges"), num(r, "peak_rss_mb")) for r in rows])
    edges = ae * 1e5 ** be
    print("k=%s d=%s: |E| ~ |V|^%.2f, seconds ~ |E|^%.2f, peak RSS ~ |E|^%.2f; at 100,000 vertices: "
          "%.3g edges, %.0f s, %.0f MB" % (k, d, be, bt, bm, edges, at * edges ** bt, am * edges ** bm))
PY
