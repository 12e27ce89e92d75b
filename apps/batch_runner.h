#pragma once
// Runs a planned batch: resumable (each finished job's result is one JSON
// file, written atomically; a rerun skips it), PRM* roadmaps cached as HDF5,
// `jobs` jobs at once, progress with an ETA.
#include <nlohmann/json.hpp>

#include "batch_plan.h"
#include "console.h"

namespace rsec::app {

class BatchRunner {
 public:
  explicit BatchRunner(BatchSettings settings);
  // Lists the jobs (done or to do) and an estimate of the time left.
  void dryRun() const;
  // Runs every unfinished job; returns how many ran.
  std::size_t run();
  const BatchSettings& settings() const { return settings_; }
  std::string jobsDir() const;

 private:
  void runOne(const BatchRun& run, std::size_t& done, std::size_t total, ProgressPrinter& progress);
  bool finished(const Job& job) const;

  BatchSettings settings_;
  std::vector<BatchRun> plan_;
};

}  // namespace rsec::app
