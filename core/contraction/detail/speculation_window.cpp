#include "rsec/core/contraction/detail/speculation_window.h"

#include <algorithm>

namespace rsec {

namespace {
std::uint64_t at(const std::vector<std::uint64_t>& v, VertexId x) { return x < v.size() ? v[x] : 0; }
}  // namespace

template <class State>
bool BasicSpeculationWindow<State>::stale(const Attempt& a) const {
  return a.evaluated_at == 0 || at(changed_at_, a.entry.u) >= a.evaluated_at ||
         at(changed_at_, a.entry.v) >= a.evaluated_at;
}

namespace {
// The window halves when thrown-away evaluations cost more than kShrinkAbove
// of the motion checks, and doubles when they cost less than kGrowBelow,
// judged every kEpochMotions motion checks.
constexpr double kShrinkAbove = 0.06, kGrowBelow = 0.02;
constexpr std::uint64_t kEpochMotions = 4096;
}  // namespace

template <class State>
void BasicSpeculationWindow<State>::discard(const Attempt& a) {
  if (a.evaluated_at == 0) return;
  ++wasted_;
  wasted_motions_ += a.stats.motion_checks;
  epoch_wasted_motions_ += a.stats.motion_checks;
}

template <class State>
void BasicSpeculationWindow<State>::adapt() {
  if (epoch_motions_ < kEpochMotions) return;
  const double waste = static_cast<double>(epoch_wasted_motions_) / static_cast<double>(epoch_motions_);
  if (waste > kShrinkAbove) size_ = std::max<std::size_t>(1, size_ / 2);
  else if (waste < kGrowBelow) size_ = std::min(capacity_, 2 * size_);
  epoch_motions_ = epoch_wasted_motions_ = 0;
}

template <class State>
void BasicSpeculationWindow<State>::refill(EdgeQueue& queue, const RoadmapGraph& g) {
  while (const QueueEntry* top = queue.peek(g)) {
    if (attempts_.size() >= size_) {
      if (!top->before(attempts_.back().entry)) return;
      discard(attempts_.back());
      queue.putBack(attempts_.back().entry);
      attempts_.pop_back();
    }
    Attempt a;
    a.entry = *queue.pop(g);
    const auto history = queue.history(a.entry.u, a.entry.v);
    a.tries = history.tries;
    a.suspect = history.suspect;
    const auto at = std::upper_bound(attempts_.begin(), attempts_.end(), a,
                                     [](const Attempt& x, const Attempt& y) { return x.entry.before(y.entry); });
    attempts_.insert(at, a);
  }
}

template <class State>
auto BasicSpeculationWindow<State>::next(EdgeQueue& queue, const RoadmapGraph& g) -> Attempt* {
  while (!attempts_.empty() && !queue.live(g, attempts_.front().entry)) {  // re-keyed or gone
    discard(attempts_.front());
    attempts_.pop_front();
  }
  refill(queue, g);
  if (attempts_.empty()) return nullptr;
  if (stale(attempts_.front())) {
    std::vector<Attempt*> todo;
    for (Attempt& a : attempts_) {
      if (!stale(a)) continue;
      discard(a);
      todo.push_back(&a);
    }
    executor_.allOf(todo.size(), [&](std::size_t i, const std::atomic<bool>&) {
      evaluate_(*todo[i]);
      todo[i]->evaluated_at = commits_;
      return true;
    });
    for (const Attempt* a : todo) epoch_motions_ += a->stats.motion_checks;
    adapt();
  }
  return &attempts_.front();
}

template <class State>
void BasicSpeculationWindow<State>::committed(std::span<const VertexId> changed) {
  ++commits_;
  for (VertexId x : changed) {
    if (x >= changed_at_.size()) changed_at_.resize(x + 1, 0);
    changed_at_[x] = commits_ - 1;
  }
  attempts_.pop_front();
}

template class BasicSpeculationWindow<State>;
template class BasicSpeculationWindow<JointState>;

}  // namespace rsec
