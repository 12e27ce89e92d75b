#pragma once
// rsec batch under MPI (`mpirun -np N rsec batch ...`, `srun`): every rank
// plans the same job list; rank 0 hands the jobs out one at a time
// (JobDispatcher, largest first) to the ranks that ask, runs jobs itself
// meanwhile, and writes the tables at the end. Each rank writes each finished
// job file as a single process does, so a rerun with any number of ranks
// resumes. Ranks send a heartbeat every second while they work; one silent
// for --rank-timeout seconds is counted as dead and loses only its current job
// (for the others to go on, Open MPI needs `mpirun --enable-recovery`, Slurm
// `srun --no-kill`).
#include <cstddef>
#include <functional>

#include "batch/batch_runner.h"

namespace rsec::app {

// Whether an MPI launcher (mpirun, srun) started this process.
bool launchedByMpi();

// Runs the batch across the ranks. On rank 0, `report(jobs_run)` then writes
// the tables; returns the process's exit code.
int runBatchMpi(BatchRunner& runner, const std::function<int(std::size_t)>& report);

}  // namespace rsec::app
