#include "local_planner.h"

#include <utility>
#include <vector>

namespace rsec {

bool LocalPlanner::motionValid(const State& a, const State& b, const std::atomic<bool>* cancelled) const {
  calls_.fetch_add(1, std::memory_order_relaxed);
  const int n = static_cast<int>(space_.validSegmentCount(a, b));
  if (n < 2) return true;
  // Breadth-first bisection of the interior indices [1, n-1], as OMPL does.
  std::vector<std::pair<int, int>> ranges{{1, n - 1}};
  ranges.reserve(static_cast<std::size_t>(n));
  for (std::size_t head = 0; head < ranges.size(); ++head) {
    if (cancelled && cancelled->load(std::memory_order_relaxed)) return false;
    const auto [lo, hi] = ranges[head];
    const int mid = (lo + hi) / 2;
    if (!world_.isValid(SE3Space::interpolate(a, b, static_cast<double>(mid) / n))) return false;
    if (lo < mid) ranges.emplace_back(lo, mid - 1);
    if (hi > mid) ranges.emplace_back(mid + 1, hi);
  }
  return true;
}

}  // namespace rsec
