#include "batch/batch_dispatch.h"

#include <algorithm>

namespace rsec::app {

JobDispatcher::JobDispatcher(std::vector<DispatchJob> jobs, std::vector<bool> runs_on_disk, unsigned ranks)
    : jobs_(std::move(jobs)),
      taken_(jobs_.size(), false),
      on_disk_(std::move(runs_on_disk)),
      building_(on_disk_.size()),
      state_(ranks, RankState::Working),
      current_(ranks) {
  std::stable_sort(jobs_.begin(), jobs_.end(), [](const DispatchJob& a, const DispatchJob& b) { return a.cost > b.cost; });
  // A run whose Original job is finished has its roadmap on disk already;
  // one whose Original is missing but roadmap cached needs no builder either.
  std::vector<bool> original_todo(on_disk_.size(), false);
  for (const DispatchJob& j : jobs_) original_todo[j.ref.run] = original_todo[j.ref.run] || j.builds_roadmap;
  for (std::size_t r = 0; r < on_disk_.size(); ++r) on_disk_[r] = on_disk_[r] || !original_todo[r];
}

bool JobDispatcher::ready(const DispatchJob& j) const {
  const std::size_t run = j.ref.run;
  if (on_disk_[run]) return true;
  if (building_[run]) return false;
  // Nobody builds it: its Original job may; the others only once that job is lost.
  const bool original_pending = std::any_of(jobs_.begin(), jobs_.end(), [&](const DispatchJob& o) {
    return o.ref.run == run && o.builds_roadmap && !taken_[&o - jobs_.data()];
  });
  return j.builds_roadmap || !original_pending;
}

JobDispatcher::Answer JobDispatcher::next(unsigned rank) {
  if (failure_) {
    state_[rank] = RankState::Stopped;
    return {Answer::Stop};
  }
  bool any_left = false;
  for (std::size_t i = 0; i < jobs_.size(); ++i) {
    if (taken_[i]) continue;
    any_left = true;
    if (!ready(jobs_[i])) continue;
    taken_[i] = true;
    current_[rank] = jobs_[i].ref;
    if (!on_disk_[jobs_[i].ref.run]) building_[jobs_[i].ref.run] = rank;
    return {Answer::Run, jobs_[i].ref};
  }
  if (any_left) return {Answer::Wait};
  state_[rank] = RankState::Stopped;
  return {Answer::Stop};
}

void JobDispatcher::finished(unsigned rank, bool ok) {
  if (!current_[rank]) return;
  const std::size_t run = current_[rank]->run;
  if (ok) {
    ++done_;
    on_disk_[run] = true;  // every job loads or builds its run's roadmap first
  } else {
    if (!failure_) failure_ = current_[rank];
  }
  if (building_[run] == rank) building_[run].reset();
  current_[rank].reset();
}

void JobDispatcher::lost(unsigned rank) {
  state_[rank] = RankState::Dead;
  if (!current_[rank]) return;
  lost_.push_back(*current_[rank]);
  if (building_[current_[rank]->run] == rank) building_[current_[rank]->run].reset();
  current_[rank].reset();
}

std::size_t JobDispatcher::deadRanks() const {
  return static_cast<std::size_t>(std::count(state_.begin(), state_.end(), RankState::Dead));
}

bool JobDispatcher::everyRankStopped() const {
  return std::none_of(state_.begin(), state_.end(), [](RankState s) { return s == RankState::Working; });
}

}  // namespace rsec::app
