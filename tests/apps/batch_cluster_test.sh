#!/usr/bin/env bash
# rsec batch split across processes (docs/CLUSTER.md), end to end:
#   shards RSEC  --shard 0/2 and 1/2 cover every job once; run at the same
#                time into one directory (sharing its PRM* roadmaps) they give
#                the job files of one process, as --jobs 3 at two threads does
#   mpi RSEC     mpirun -np 3 gives the job files of one process; a rank killed
#                mid-way loses at most its job, the others finish, and a rerun
#                with another rank count completes the tables
set -euo pipefail
mode=$1 rsec=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
args=(batch --quick --vertices 300 --scenarios easy,alpha --runs 2 --queries 15 --connectivity 40
      --drifts 0.02,0.1 --spanner-k 1,3 --certificates on)
fail() { echo "FAIL: $*" >&2; exit 1; }
jobs_in() { ls "$1"/quick-n*/jobs/*.json | wc -l; }

"$rsec" --threads 1 "${args[@]}" --out "$work/one" > "$work/one.log" 2>&1

if [ "$mode" = shards ]; then
  "$rsec" "${args[@]}" --out "$work/one" --dry-run | awk '$1 == "done" {print $2}' | sort > "$work/all"
  for i in 0 1; do
    "$rsec" "${args[@]}" --out "$work/x" --dry-run --shard $i/2 | awk '$1 == "todo" {print $2}' > "$work/shard$i"
  done
  [ "$(wc -l < "$work/all")" -eq 20 ] || fail "expected 20 jobs, got $(wc -l < "$work/all")"
  [ -s "$work/shard0" ] && [ -s "$work/shard1" ] || fail "a shard is empty"
  sort "$work/shard0" "$work/shard1" | diff - "$work/all" || fail "shards do not cover every job exactly once"
  "$rsec" --threads 1 "${args[@]}" --out "$work/sharded" --shard 0/2 > "$work/s0.log" 2>&1 &
  "$rsec" --threads 1 "${args[@]}" --out "$work/sharded" --shard 1/2 > "$work/s1.log" 2>&1
  wait $!
  "$rsec" "${args[@]}" --out "$work/sharded" --report-only > "$work/report.log" || fail "report: $(cat "$work/report.log")"
  grep -q "20 results" "$work/report.log" || fail "report: $(cat "$work/report.log")"
  python3 "$here/same_jobs.py" "$work/sharded/quick-n300/jobs" "$work/one/quick-n300/jobs"
  ls "$work"/sharded/roadmaps/*.lock 2>/dev/null && fail "a roadmap claim was left behind"
  "$rsec" --threads 2 "${args[@]}" --out "$work/many" --jobs 3 > "$work/many.log" 2>&1 || fail "$(cat "$work/many.log")"
  grep -q "20 jobs run.*core utilisation [0-9]* %" "$work/many.log" || fail "no utilisation: $(cat "$work/many.log")"
  python3 "$here/same_jobs.py" "$work/many/quick-n300/jobs" "$work/one/quick-n300/jobs"
  echo "PASS shards"
  exit 0
fi

mpirun=(mpirun --oversubscribe --bind-to none)
[ "$(id -u)" -eq 0 ] && mpirun+=(--allow-run-as-root)
"${mpirun[@]}" -np 3 "$rsec" --threads 1 "${args[@]}" --out "$work/mpi" > "$work/mpi.log" 2>&1 ||
  fail "mpirun: $(cat "$work/mpi.log")"
grep -q "20 jobs run" "$work/mpi.log" || fail "$(cat "$work/mpi.log")"
python3 "$here/same_jobs.py" "$work/mpi/quick-n300/jobs" "$work/one/quick-n300/jobs"

# Larger jobs, so that rank 2 dies with work to do. --enable-recovery: Open MPI
# keeps the other ranks running.
big=(batch --quick --vertices 1500 --scenarios easy --runs 2 --queries 15 --connectivity 40
     --drifts 0.02,0.04,0.08,0.16 --spanner-k 1 --rank-timeout 3)
"${mpirun[@]}" --enable-recovery -np 3 "$rsec" --threads 1 "${big[@]}" --out "$work/kill" > "$work/kill.log" 2>&1 &
launcher=$!
victim=
for _ in $(seq 600); do
  if [ -z "$victim" ]; then
    for p in $(pgrep -f "$work/kill" || true); do
      tr '\0' '\n' < /proc/$p/environ 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=2 && victim=$p
    done
  fi
  # Once a roadmap is on disk, its run's RSEC jobs go out: rank 2 gets one.
  [ -n "$victim" ] && ls "$work"/kill/roadmaps/*.h5 > /dev/null 2>&1 && break
  sleep 0.1
done
[ -n "$victim" ] || fail "rank 2 never started"
sleep 1
kill -KILL "$victim"
status=0
wait $launcher || status=$?
[ $status -le 1 ] || fail "mpirun exit $status: $(cat "$work/kill.log")"
grep -q "rank 2 silent" "$work/kill.log" || fail "rank 0 did not notice: $(cat "$work/kill.log")"
grep -q "tables.md" "$work/kill.log" || fail "rank 0 wrote no report: $(cat "$work/kill.log")"
before=$(jobs_in "$work/kill")
"${mpirun[@]}" -np 2 "$rsec" --threads 1 "${big[@]}" --out "$work/kill" > "$work/rerun.log" 2>&1 ||
  fail "rerun: $(cat "$work/rerun.log")"
[ "$(jobs_in "$work/kill")" -eq 12 ] || fail "rerun left $(jobs_in "$work/kill") of 12 jobs"
grep -q "$((12 - before)) jobs run, 12 results" "$work/rerun.log" || fail "rerun: $(cat "$work/rerun.log")"
echo "PASS mpi (rank 2 killed with $before of 12 jobs written; exit $status)"
