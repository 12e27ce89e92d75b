#include "contractibility.h"

#include <algorithm>

namespace rsec {

namespace {
// Drift checks are cheap distance computations: one piece checks a block.
constexpr std::size_t kDriftBlock = 256;
}  // namespace

bool ContractibilityChecker::driftHolds(const Roadmap& g, std::span<const VertexId> ancestors, const State& p) const {
  const std::size_t blocks = (ancestors.size() + kDriftBlock - 1) / kDriftBlock;
  return executor_.allOf(blocks, [&](std::size_t b, const std::atomic<bool>&) {
    const std::size_t end = std::min(ancestors.size(), (b + 1) * kDriftBlock);
    for (std::size_t i = b * kDriftBlock; i < end; ++i)
      if (SE3Space::distance(g.originalState(ancestors[i]), p) > drift_bound_) return false;
    return true;
  });
}

std::vector<VertexId> ContractibilityChecker::checkOrder(const Roadmap& g, const State& p,
                                                         std::span<const VertexId> to_connect) {
  std::vector<std::pair<double, VertexId>> keyed;
  keyed.reserve(to_connect.size());
  for (VertexId w : to_connect) keyed.emplace_back(-SE3Space::distance(g.state(w), p), w);
  std::sort(keyed.begin(), keyed.end());
  std::vector<VertexId> order;
  order.reserve(keyed.size());
  for (const auto& [_, w] : keyed) order.push_back(w);
  return order;
}

CheckResult ContractibilityChecker::check(const Roadmap& g, VertexId u, VertexId v, const State& p,
                                          std::span<const VertexId> to_connect, CheckStats& stats) const {
  if (!driftHolds(g, g.ancestors(u), p) || !driftHolds(g, g.ancestors(v), p)) {
    ++stats.drift_failures;
    return CheckResult::DriftViolated;
  }
  const auto order = checkOrder(g, p, to_connect);
  std::size_t started = 0;
  const bool ok = executor_.allOf(
      order.size(),
      [&](std::size_t i, const std::atomic<bool>& cancelled) {
        return planner_.motionValid(g.state(order[i]), p, &cancelled);
      },
      &started);
  stats.motion_checks += started;
  stats.motions_skipped += order.size() - started;
  if (!ok) ++stats.motion_failures;
  return ok ? CheckResult::Contractible : CheckResult::MotionBlocked;
}

}  // namespace rsec
