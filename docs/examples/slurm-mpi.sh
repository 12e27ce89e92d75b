#!/bin/bash
# rsec's dense experiment as one MPI job: rank 0 hands out the jobs, every
# rank runs one at a time with TBB on its cores. Resubmit the same script to
# resume: finished jobs are skipped.
#SBATCH --job-name=rsec-dense
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=4
#SBATCH --time=12:00:00
#SBATCH --output=rsec-dense-%j.log
set -euo pipefail
# --no-kill: a node that fails takes only its rank's current job with it.
srun --no-kill --cpu-bind=cores rsec --threads "$SLURM_CPUS_PER_TASK" \
  batch --setting dense --heuristics deg_sum,fifo,compressibility,clearance --out "$HOME/rsec-dense"
# With Open MPI's launcher instead of srun:
#   mpirun --enable-recovery -np "$SLURM_NTASKS" --bind-to none rsec --threads 4 batch ...
