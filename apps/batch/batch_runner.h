#pragma once
// Runs a planned batch: resumable (each finished job's result is one JSON
// file, written atomically; a rerun skips it), PRM* roadmaps cached as HDF5
// and shared between processes, `jobs` jobs at once, progress with an ETA.
// The same runner serves one process, a shard of a job array, and each rank
// of an MPI run (batch_mpi.h), which takes its jobs one at a time.
#include <memory>
#include <vector>

#include "batch/batch_plan.h"
#include "common/console.h"

namespace rsec::app {

// What every job of a run needs: the scenario, the original roadmap and its
// evaluation on the run's queries (built or loaded once per process).
struct LoadedRun;
struct JobRecord;

// The run a process holds in memory between its jobs (one at a time).
class HeldRun {
 public:
  HeldRun();
  ~HeldRun();
  HeldRun(const HeldRun&) = delete;
  HeldRun& operator=(const HeldRun&) = delete;

 private:
  friend class BatchRunner;
  std::unique_ptr<LoadedRun> context_;
};

// What a run of the batch did: jobs, wall time, and the process's CPU time,
// whose share of wall x cores is the core utilisation.
struct BatchRunStats {
  std::size_t jobs = 0;
  double seconds = 0, cpu_seconds = 0;
  int cores = 1;
  double utilisation() const { return seconds > 0 ? cpu_seconds / (seconds * cores) : 0.0; }
};

class BatchRunner {
 public:
  explicit BatchRunner(BatchSettings settings);
  ~BatchRunner();
  // Lists this process's jobs (done or to do) and an estimate of the time left.
  void dryRun() const;
  // Runs every unfinished job of this process (all, or the shard's), --jobs
  // at once (auto: one per core).
  BatchRunStats run();
  unsigned workers() const;

  const BatchSettings& settings() const { return settings_; }
  const std::vector<BatchRun>& plan() const { return plan_; }
  const Job& job(JobRef r) const { return plan_[r.run].jobs[r.job]; }
  std::string jobsDir() const;
  std::string profilesDir() const;  // --profiles: where each contracting job's attempts went
  std::string roadmapPath(const BatchRun& run) const;  // its PRM* roadmap's cache file
  bool finished(const Job& job) const;  // its file reads back whole
  // Creates the output directories; with `remove_temporaries`, also deletes
  // what interrupted runs left (only safe when no other process writes there).
  void prepareOutput(bool remove_temporaries) const;
  // Runs one job, first making `cache` hold its run (kept for the next job).
  void runJob(JobRef ref, HeldRun& held) const;

 private:
  std::size_t runScheduled(const std::vector<std::vector<const Job*>>& todo, std::size_t total,
                           ProgressPrinter& progress) const;
  // `progress`: the PRM* build's, the job's (none: silent).
  std::unique_ptr<LoadedRun> loadRun(const BatchRun& run, const ProgressFn& progress) const;
  template <class Sc>  // Scenario or RobotScenario
  std::unique_ptr<LoadedRun> loadRunOf(const BatchRun& run, Sc scenario, const ProgressFn& progress) const;
  void runJob(const LoadedRun& run, const Job& job, const ProgressFn& progress) const;
  template <class Run>  // LoadedRunOf<Sc>
  void sparsifyJob(const Run& run, const Job& job, const ProgressFn& progress, JobRecord& record) const;

  BatchSettings settings_;
  std::vector<BatchRun> plan_;
};

}  // namespace rsec::app
