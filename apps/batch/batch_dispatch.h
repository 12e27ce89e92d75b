#pragma once
// Who runs which job in an MPI batch: rank 0 keeps this book and hands out
// jobs one at a time to the ranks that ask. No MPI here, so it is tested on
// its own (tests/apps/batch_dispatch_test.cpp).
//
// Largest estimated cost first. A run's RSEC and SPANNER jobs wait until its
// roadmap is on disk: its Original job builds it (and records what building
// cost), unless the rank building it died, when any job of the run may build
// it again.
#include <optional>
#include <string>
#include <vector>

#include "batch/batch_plan.h"

namespace rsec::app {

struct DispatchJob {
  JobRef ref;
  double cost;
  bool builds_roadmap;  // the run's Original job
};

class JobDispatcher {
 public:
  // `jobs` are the unfinished ones; `runs_on_disk[r]`: run r's roadmap is cached.
  JobDispatcher(std::vector<DispatchJob> jobs, std::vector<bool> runs_on_disk, unsigned ranks);

  struct Answer {
    enum Kind { Run, Wait, Stop } kind;
    JobRef job{};  // when Run
  };
  // `rank` asks for work (having reported its previous job, if any).
  Answer next(unsigned rank);
  void finished(unsigned rank, bool ok);  // its current job ended
  void lost(unsigned rank);               // it died; its current job is lost

  bool everyRankStopped() const;
  std::optional<JobRef> failure() const { return failure_; }  // the first job that failed
  bool alive(unsigned rank) const { return state_[rank] != RankState::Dead; }
  bool stopped(unsigned rank) const { return state_[rank] != RankState::Working; }
  std::optional<JobRef> current(unsigned rank) const { return current_[rank]; }
  std::size_t done() const { return done_; }
  std::size_t total() const { return jobs_.size(); }
  const std::vector<JobRef>& lostJobs() const { return lost_; }
  std::size_t deadRanks() const;

 private:
  enum class RankState { Working, Stopped, Dead };
  bool ready(const DispatchJob& j) const;

  std::vector<DispatchJob> jobs_;  // largest cost first
  std::vector<bool> taken_;
  std::vector<bool> on_disk_;                       // per run
  std::vector<std::optional<unsigned>> building_;   // per run: the rank building its roadmap
  std::vector<RankState> state_;
  std::vector<std::optional<JobRef>> current_;
  std::vector<JobRef> lost_;
  std::size_t done_ = 0;
  std::optional<JobRef> failure_;
};

}  // namespace rsec::app
