#include "rsec/core/motion/local_planner.h"

#include <climits>
#include <cmath>
#include <utility>
#include <vector>

#include "rsec/core/base/stopwatch.h"

namespace rsec {

namespace {
// A certificate is used at (1 - kCertificateMargin) of its clearance, and only
// above kMinClearance: FCL's distance and collision tests then cannot disagree.
constexpr double kCertificateMargin = 1e-6;
constexpr double kMinClearance = 1e-6;

// A clearance that certifies `segments` segments either side of its state
// (certifiedSegments' inverse, with a segment to spare against rounding).
double reach(int segments, double segment_displacement) {
  return (segments + 1) * segment_displacement / (1.0 - kCertificateMargin);
}
}  // namespace

template <class Sc>
bool BasicLocalPlanner<Sc>::isValid(const State& s) const {
  collisions_.fetch_add(1, std::memory_order_relaxed);
  return world_.isValid(s);
}

template <class Sc>
double BasicLocalPlanner<Sc>::clearance(const State& s, double enough) const {
  distances_.fetch_add(1, std::memory_order_relaxed);
  return world_.clearanceLowerBound(s, certificates_.slack, enough);
}

template <class Sc>
int BasicLocalPlanner<Sc>::certifiedSegments(double c, double segment_displacement, int n) const {
  if (!(c > kMinClearance)) return 0;
  if (segment_displacement <= 0) return n;
  return static_cast<int>(std::min<double>(n, std::floor(c * (1.0 - kCertificateMargin) / segment_displacement)));
}

// The interior indices [lo, hi] of a's and b's motion that the ends' known
// clearances do not certify, out of n segments.
template <class Sc>
typename BasicLocalPlanner<Sc>::Interior BasicLocalPlanner<Sc>::interior(const State& a, double clearance_a, const State& b,
                                              double clearance_b) const {
  const int n = static_cast<int>(space_.validSegmentCount(a, b));
  if (!certificates_.enabled || n < 2) return {n, 1, n - 1, 0.0};
  const double step = world_.displacementBound(a, b) / n;
  const double lag = world_.rotationLag(a, b);
  return {n, 1 + certifiedSegments(clearance_a, step, n), n - 1 - certifiedSegments(clearance_b - lag, step, n), step};
}

// Breadth-first bisection of [lo, hi], as OMPL does: visit(mid) returns how
// many indices on each side of mid are settled with it, or -1 to stop.
template <class Sc>
template <typename Visit>
bool BasicLocalPlanner<Sc>::bisect(int lo, int hi, Visit&& visit) {
  if (lo > hi) return true;
  std::vector<std::pair<int, int>> ranges;
  ranges.reserve(static_cast<std::size_t>(hi - lo + 1));
  ranges.emplace_back(lo, hi);
  for (std::size_t head = 0; head < ranges.size(); ++head) {
    const auto [first, last] = ranges[head];
    const int mid = (first + last) / 2;
    const int covered = visit(mid, last - first + 1);
    if (covered < 0) return false;
    if (first <= mid - 1 - covered) ranges.emplace_back(first, mid - 1 - covered);
    if (mid + 1 + covered <= last) ranges.emplace_back(mid + 1 + covered, last);
  }
  return true;
}

template <class Sc>
bool BasicLocalPlanner<Sc>::motionValid(const State& a, double clearance_a, const State& b, double clearance_b,
                               const std::atomic<bool>* cancelled) const {
  calls_.fetch_add(1, std::memory_order_relaxed);
  const Interior in = interior(a, clearance_a, b, clearance_b);
  if (in.n < 2) return true;
  if (!certificates_.enabled) return checkedValid(a, b, in, INT_MAX, cancelled);
  if (certificates_.stretch_cutoff > 0) return checkedValid(a, b, in, certificates_.stretch_cutoff, cancelled);
  const std::size_t choice = cutoffs_.choose();
  const Stopwatch clock;
  const bool valid = checkedValid(a, b, in, detail::StretchCutoffTuner::kCutoffs[choice], cancelled);
  cutoffs_.record(choice, clock.seconds());
  return valid;
}

template <class Sc>
bool BasicLocalPlanner<Sc>::checkedValid(const State& a, const State& b, const Interior& in, int cutoff,
                                const std::atomic<bool>* cancelled) const {
  return bisect(in.lo, in.hi, [&](int mid, int stretch) {
    if (cancelled && cancelled->load(std::memory_order_relaxed)) return -1;
    const State s = space_.interpolate(a, b, static_cast<double>(mid) / in.n);
    if (stretch > cutoff) {
      // A long uncertified stretch: a clearance at its middle settles more than one check.
      // It settles nothing beyond the stretch's ends (stretch / 2 states on the longer
      // side), so no more is asked for.
      const double c = space_.inBounds(s) ? clearance(s, reach(stretch / 2, in.step)) : 0.0;
      if (c <= kMinClearance && !isValid(s)) return -1;  // near contact: the plain check decides
      return certifiedSegments(c, in.step, in.n);
    }
    return isValid(s) ? 0 : -1;
  });
}

template <class Sc>
bool BasicLocalPlanner<Sc>::screenValid(const State& a, double clearance_a, const State& b, double clearance_b, int from,
                               int to, const std::atomic<bool>* cancelled) const {
  const Interior in = interior(a, clearance_a, b, clearance_b);
  if (in.n < 2) return true;
  int visited = 0;
  bool valid = true;
  bisect(in.lo, in.hi, [&](int mid, int) {
    if (visited >= to || (cancelled && cancelled->load(std::memory_order_relaxed))) return -1;
    if (visited++ >= from) valid = isValid(space_.interpolate(a, b, static_cast<double>(mid) / in.n));
    return valid ? 0 : -1;
  });
  return valid;
}

template <class Sc>
bool BasicLocalPlanner<Sc>::probeValid(const State& a, double clearance_a, const State& b, double clearance_b,
                              const Executor& executor) const {
  calls_.fetch_add(1, std::memory_order_relaxed);
  const Interior in = interior(a, clearance_a, b, clearance_b);
  if (in.n < 2) return true;
  std::vector<int> order;
  bisect(in.lo, in.hi, [&](int mid, int) {
    order.push_back(mid);
    return 0;
  });
  return executor.allOf(order.size(), [&](std::size_t i, const std::atomic<bool>&) {
    return isValid(space_.interpolate(a, b, static_cast<double>(order[i]) / in.n));
  });
}

template class BasicLocalPlanner<Scenario>;
template class BasicLocalPlanner<RobotScenario>;

}  // namespace rsec
