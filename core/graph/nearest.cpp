#include "rsec/core/graph/nearest.h"

#include <algorithm>
#include <queue>

namespace rsec {

namespace {

// A cheap lower bound of the distance, and the distance given it.
double lowerBound(const SE3Metric&, const State& a, const State& b) { return (a.t - b.t).norm(); }
double completed(const SE3Metric&, const State& a, const State& b, double lower) {
  return lower + SE3Space::rotationDistance(a.q, b.q);
}
double lowerBound(const JointSpace&, const JointState&, const JointState&) { return 0.0; }
double completed(const JointSpace& space, const JointState& a, const JointState& b, double) {
  return space.distance(a, b);
}

}  // namespace

template <class Metric>
std::vector<NeighborCandidate> kNearest(const Metric& metric, std::span<const typename Metric::State> points,
                                        const typename Metric::State& q, unsigned k,
                                        std::optional<std::uint32_t> skip) {
  std::priority_queue<NeighborCandidate> best;  // max-heap: the worst kept one on top
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if (skip && *skip == i) continue;
    const double lower = lowerBound(metric, points[i], q);
    if (best.size() == k && lower > best.top().distance) continue;
    const NeighborCandidate c{completed(metric, points[i], q, lower), i};
    if (best.size() < k) {
      best.push(c);
    } else if (c < best.top()) {
      best.pop();
      best.push(c);
    }
  }
  std::vector<NeighborCandidate> out(best.size());
  for (auto it = out.rbegin(); it != out.rend(); ++it, best.pop()) *it = best.top();
  return out;
}

template <class Metric>
std::vector<NeighborCandidate> withinRadius(const Metric& metric, std::span<const typename Metric::State> points,
                                            const typename Metric::State& q, double r,
                                            std::optional<std::uint32_t> skip) {
  std::vector<NeighborCandidate> out;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if (skip && *skip == i) continue;
    const double lower = lowerBound(metric, points[i], q);
    if (lower > r) continue;
    const double d = completed(metric, points[i], q, lower);
    if (d <= r) out.push_back({d, i});
  }
  std::sort(out.begin(), out.end());
  return out;
}

#define RSEC_NEAREST(Metric)                                                                                    \
  template std::vector<NeighborCandidate> kNearest(const Metric&, std::span<const Metric::State>,              \
                                                   const Metric::State&, unsigned, std::optional<std::uint32_t>); \
  template std::vector<NeighborCandidate> withinRadius(const Metric&, std::span<const Metric::State>,          \
                                                       const Metric::State&, double, std::optional<std::uint32_t>);
RSEC_NEAREST(SE3Metric)
RSEC_NEAREST(JointSpace)
#undef RSEC_NEAREST

}  // namespace rsec
