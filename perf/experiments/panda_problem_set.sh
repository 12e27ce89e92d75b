#!/bin/bash
# The problem set answered from one roadmap: a Panda roadmap built once for
# the robot alone (rsec generate on a .cfg without a scene), RSEC's sparse
# versions of it, and `rsec bench --roadmap` planning each problem lazily in
# its own scene beside OMPL's RRTConnect. The problems are procedural
# (panda_problem_set.py: 4 classes, a scene each); those whose start or goal
# is in collision are dropped first, by a bench pass that only checks them.
# A second set of the same classes (seed 2) has each goal picked in its own
# scene within 2 cm of an obstacle or the arm (build/perf/problem_ends), as
# a grasp's is.
# Usage: perf/experiments/panda_problem_set.sh [VERTICES] [CANDIDATES_PER_CLASS] [DRIFTS...]
#   (from the repository root; results/panda-problem-set: 10000 60 0.16 0.24 0.32)
set -euo pipefail
n=${1:-10000}; candidates=${2:-60}; shift 2 || true
drifts=("${@:-0.16 0.24 0.32}"); drifts=(${drifts[@]})
rsec=${RSEC:-build/apps/rsec}
out=${OUT:-/tmp/panda-problem-set}
here=$(dirname "$0")
rm -rf "$out"; mkdir -p "$out"
/usr/bin/python3 "$here/panda_problem_set.py" "$out" "$candidates" 1
"$rsec" bench "$out/set" --robot "$out/robot.cfg" --time-limit 0.001 -o "$out/ends" -q > /dev/null || true
/usr/bin/python3 - "$out" <<'EOF'
import glob, json, os, shutil, sys
out = sys.argv[1]
for f in sorted(glob.glob(out + "/ends/problems/*.json")):
    j = json.load(open(f))
    if j["start_valid"] and j["goal_valid"]:
        folder = os.path.join(out, "valid", j["set"])
        os.makedirs(folder, exist_ok=True)
        k = len(os.listdir(folder)) // 2 + 1
        shutil.copy(j["scene"], "%s/scene%04d.yaml" % (folder, k))
        shutil.copy(j["request"], "%s/request%04d.yaml" % (folder, k))
EOF
/usr/bin/time -f "generate: %e s" "$rsec" generate -s "$out/robot.cfg" -n "$n" -o "$out/panda-$n.h5" -q
roadmaps=(--roadmap "$out/panda-$n.h5")
for d in "${drifts[@]}"; do
  /usr/bin/time -f "sparsify d=$d: %e s" "$rsec" sparsify "$out/panda-$n.h5" --drift "$d" -o "$out/panda-$n-rsec-$d.h5" -q
  roadmaps+=(--roadmap "$out/panda-$n-rsec-$d.h5")
done
for f in "$out"/panda-*.h5; do "$rsec" roadmap info "$f" | head -3; done
"$rsec" bench "$out/valid" --robot "$out/robot.cfg" "${roadmaps[@]}" -o "$out/bench" -q
/usr/bin/python3 "$here/panda_problem_set.py" "$out/near" 30 2
"${PROBLEM_ENDS:-build/perf/problem_ends}" "$out/near/robot.cfg" "$out/near/set" --near 0.02
"$rsec" bench "$out/near/set" --robot "$out/near/robot.cfg" "${roadmaps[@]}" -o "$out/bench-near" -q
