#!/bin/bash
# rsec's dense experiment as a Slurm job array, without MPI: task I of N runs
# shard I/N (a fixed split balanced by estimated cost). All tasks write to the
# same directory and share its PRM* roadmaps. When all are done:
#   sbatch --dependency=afterany:<this job's id> --wrap "rsec batch --setting dense ... --report-only --out $HOME/rsec-dense"
#SBATCH --job-name=rsec-dense
#SBATCH --array=0-15
#SBATCH --cpus-per-task=4
#SBATCH --time=12:00:00
#SBATCH --output=rsec-dense-%A-%a.log
set -euo pipefail
rsec --threads "$SLURM_CPUS_PER_TASK" batch --setting dense \
  --heuristics deg_sum,fifo,compressibility,clearance --out "$HOME/rsec-dense" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
