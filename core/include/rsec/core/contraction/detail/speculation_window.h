#pragma once
// The next entries of the RSEC queue, evaluated ahead of their commit
// (deterministic reservations, Blelloch, Fineman, Gibbons, Shun, PPoPP 2012).
// The loop still commits serially, in queue order, so the result is the
// serial algorithm's: the window holds the first entries of the queue in
// order (a newly pushed entry that comes earlier takes its place), and an
// evaluation is used only if no commit since it was made changed the
// neighbourhood of its edge's ends (else it is made again).
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "rsec/core/contraction/detail/contractibility.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/contraction/detail/edge_queue.h"

namespace rsec {

template <class State>
struct BasicAttempt {
  QueueEntry entry{};
  std::uint32_t tries = 0;  // of the edge before this attempt: keys its contraction point
  std::optional<VertexId> suspect;  // its motion is checked first (EdgeQueue::History)
  BasicCandidate<State> candidate{};
  Verdict verdict;
  CheckStats stats;
  std::uint64_t evaluated_at = 0;  // commit count when evaluated; 0: not evaluated
};

template <class State>
class BasicSpeculationWindow {
 public:
  using Attempt = BasicAttempt<State>;
  using Evaluate = std::function<void(Attempt&)>;
  // `capacity` bounds the window; its size adapts below that to the work
  // speculation wastes (see adapt()).
  BasicSpeculationWindow(std::size_t capacity, const Executor& executor, Evaluate evaluate)
      : capacity_(capacity), size_(1), executor_(executor), evaluate_(std::move(evaluate)) {}

  // The first attempt in queue order, evaluated and still valid; nothing when
  // the queue is exhausted. The caller commits it, then calls committed().
  Attempt* next(EdgeQueue& queue, const RoadmapGraph& g);
  // The front attempt was committed; `changed` are the vertices whose
  // neighbourhood it changed (none for a failure).
  void committed(std::span<const VertexId> changed);

  std::uint64_t wastedEvaluations() const { return wasted_; }
  std::uint64_t wastedMotionChecks() const { return wasted_motions_; }

 private:
  bool stale(const Attempt& a) const;
  void discard(const Attempt& a);
  void adapt();
  // Keeps the invariant: the attempts, sorted, come before every live entry
  // of the queue. A push since the last call may come before some of them:
  // it takes its place and, in a full window, the last attempt goes back.
  void refill(EdgeQueue& queue, const RoadmapGraph& g);

  std::size_t capacity_;
  std::size_t size_;  // in force: 1 ... capacity_
  const Executor& executor_;
  Evaluate evaluate_;
  std::deque<Attempt> attempts_;
  std::vector<std::uint64_t> changed_at_;  // vertex -> commit count of the last change of its neighbourhood
  std::uint64_t commits_ = 1;
  std::uint64_t wasted_ = 0, wasted_motions_ = 0;
  std::uint64_t epoch_motions_ = 0, epoch_wasted_motions_ = 0;  // since the size last changed
};

}  // namespace rsec
