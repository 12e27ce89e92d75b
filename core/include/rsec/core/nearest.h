#pragma once
// Exact nearest neighbours under the SE(3) metric by a pruned linear scan:
// translation distance is a lower bound of the SE(3) distance, so the
// rotation term is computed only for candidates that can still make the cut.
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "rsec/core/se3_space.h"

namespace rsec {

struct NeighborCandidate {
  double distance;
  std::uint32_t index;
  auto operator<=>(const NeighborCandidate&) const = default;  // ties by index: deterministic
};

// The k nearest points to q (skipping index `skip`), closest first.
std::vector<NeighborCandidate> kNearest(std::span<const State> points, const State& q, unsigned k,
                                        std::optional<std::uint32_t> skip = std::nullopt);
// Every point within distance r of q (skipping `skip`), closest first.
std::vector<NeighborCandidate> withinRadius(std::span<const State> points, const State& q, double r,
                                            std::optional<std::uint32_t> skip = std::nullopt);

}  // namespace rsec
