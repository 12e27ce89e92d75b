#pragma once
// Straight-line motions checked as OMPL's DiscreteMotionValidator: the motion
// is split into validSegmentCount segments and the interior states are
// checked in bisection order, so a blocked motion fails early. Both ends are
// taken as valid: every caller has already checked them as vertices.
#include <atomic>
#include <cstdint>

#include "collision_world.h"
#include "se3_space.h"

namespace rsec {

class LocalPlanner {
 public:
  LocalPlanner(const SE3Space& space, const CollisionWorld& world) : space_(space), world_(world) {}

  // True when every interior state is valid. Stops early (returning false)
  // once `cancelled` is set by another task that already found a failure.
  bool motionValid(const State& a, const State& b, const std::atomic<bool>* cancelled = nullptr) const;

  std::uint64_t callCount() const { return calls_.load(std::memory_order_relaxed); }

 private:
  const SE3Space& space_;
  const CollisionWorld& world_;
  mutable std::atomic<std::uint64_t> calls_{0};
};

}  // namespace rsec
