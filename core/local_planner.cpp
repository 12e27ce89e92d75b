#include "rsec/core/local_planner.h"

#include <cmath>
#include <utility>
#include <vector>

namespace rsec {

namespace {
// A certificate is used at (1 - kCertificateMargin) of its clearance, and only
// above kMinClearance: FCL's distance and collision tests then cannot disagree.
constexpr double kCertificateMargin = 1e-6;
constexpr double kMinClearance = 1e-6;
}  // namespace

bool LocalPlanner::isValid(const State& s) const {
  collisions_.fetch_add(1, std::memory_order_relaxed);
  return world_.isValid(s);
}

double LocalPlanner::clearance(const State& s) const {
  distances_.fetch_add(1, std::memory_order_relaxed);
  return world_.clearanceLowerBound(s, certificates_.slack);
}

int LocalPlanner::certifiedSegments(double c, double segment_displacement, int n) const {
  if (!(c > kMinClearance)) return 0;
  if (segment_displacement <= 0) return n;
  return static_cast<int>(std::min<double>(n, std::floor(c * (1.0 - kCertificateMargin) / segment_displacement)));
}

bool LocalPlanner::motionValid(const State& a, double clearance_a, const State& b, double clearance_b,
                               const std::atomic<bool>* cancelled, bool probe) const {
  calls_.fetch_add(1, std::memory_order_relaxed);
  const int n = static_cast<int>(space_.validSegmentCount(a, b));
  if (n < 2) return true;
  const bool certify = certificates_.enabled;
  const double step = certify ? SE3Space::displacementBound(a, b, world_.robotRadius()) / n : 0.0;
  const int lo = 1 + (certify ? certifiedSegments(clearance_a, step, n) : 0);
  const double lag = certify ? SE3Space::rotationLag(a, b, world_.robotRadius()) : 0.0;
  const int hi = n - 1 - (certify ? certifiedSegments(clearance_b - lag, step, n) : 0);
  // Breadth-first bisection of the uncertified interior indices, as OMPL does.
  std::vector<std::pair<int, int>> ranges;
  if (lo <= hi) ranges.emplace_back(lo, hi);
  ranges.reserve(static_cast<std::size_t>(n));
  for (std::size_t head = 0; head < ranges.size(); ++head) {
    if (cancelled && cancelled->load(std::memory_order_relaxed)) return false;
    const auto [first, last] = ranges[head];
    const int mid = (first + last) / 2;
    const State s = SE3Space::interpolate(a, b, static_cast<double>(mid) / n);
    int covered = 0;  // segments on each side of mid that its own certificate covers
    if (certify && !probe && last - first + 1 > certificates_.stretch_cutoff) {
      const double c = space_.inBounds(s) ? clearance(s) : 0.0;
      covered = certifiedSegments(c, step, n);
      if (c <= kMinClearance && !isValid(s)) return false;  // near contact: the plain check decides
    } else if (!isValid(s)) {
      return false;
    }
    if (first <= mid - 1 - covered) ranges.emplace_back(first, mid - 1 - covered);
    if (mid + 1 + covered <= last) ranges.emplace_back(mid + 1 + covered, last);
  }
  return true;
}

}  // namespace rsec
