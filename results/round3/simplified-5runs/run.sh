#!/bin/bash
# Issue 32 goal 2 over 5 runs: RSEC d = 0.16 on the OMPL-built normal roadmaps (the batch's seeds 1-5),
# each query's path simplified by OMPL's PathSimplifier in both roadmaps, without and with --repair-stretch 1.2.
# Ran with a build of 0ff7a5f (sixth session), at nice 5 beside a dense batch at nice 19.
OUT=${1:-simplified-5runs}
rsec batch --setting normal --generator ompl --runs 5 --methods rsec --drifts 0.16 --simplify --out "$OUT"
rsec batch --setting normal --generator ompl --runs 5 --methods rsec --drifts 0.16 --simplify --repair-stretch 1.2 --out "$OUT"
