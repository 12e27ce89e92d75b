#include "rsec/core/nearest.h"

#include <algorithm>
#include <queue>

namespace rsec {

std::vector<NeighborCandidate> kNearest(std::span<const State> points, const State& q, unsigned k,
                                        std::optional<std::uint32_t> skip) {
  std::priority_queue<NeighborCandidate> best;  // max-heap: the worst kept one on top
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if (skip && *skip == i) continue;
    const double dt = (points[i].t - q.t).norm();
    if (best.size() == k && dt > best.top().distance) continue;
    const NeighborCandidate c{dt + SE3Space::rotationDistance(points[i].q, q.q), i};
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

std::vector<NeighborCandidate> withinRadius(std::span<const State> points, const State& q, double r,
                                            std::optional<std::uint32_t> skip) {
  std::vector<NeighborCandidate> out;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if (skip && *skip == i) continue;
    const double dt = (points[i].t - q.t).norm();
    if (dt > r) continue;
    const double d = dt + SE3Space::rotationDistance(points[i].q, q.q);
    if (d <= r) out.push_back({d, i});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace rsec
