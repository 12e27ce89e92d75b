#pragma once
// Exact nearest neighbours by a pruned linear scan. Under the SE(3) metric
// the translation distance is a lower bound of the whole, so the rotation
// term is computed only for candidates that can still make the cut; a joint
// space's distance is computed whole.
#include <compare>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rsec/core/space/joint_space.h"
#include "rsec/core/space/se3_space.h"

namespace rsec {

struct NeighborCandidate {
  double distance;
  std::uint32_t index;
  auto operator<=>(const NeighborCandidate&) const = default;  // ties by index: deterministic
};

// The k nearest points to q (skipping index `skip`), closest first.
// Metric: SE3Metric or JointSpace.
template <class Metric>
std::vector<NeighborCandidate> kNearest(const Metric& metric, std::span<const typename Metric::State> points,
                                        const typename Metric::State& q, unsigned k,
                                        std::optional<std::uint32_t> skip = std::nullopt);
// Every point within distance r of q (skipping `skip`), closest first.
template <class Metric>
std::vector<NeighborCandidate> withinRadius(const Metric& metric, std::span<const typename Metric::State> points,
                                            const typename Metric::State& q, double r,
                                            std::optional<std::uint32_t> skip = std::nullopt);

}  // namespace rsec
