#pragma once
// The robot and its environment as immutable FCL BVH models, shared by all
// threads. A check builds the robot's transform on the stack; the only shared
// mutable state is a relaxed atomic counter.
#include <atomic>
#include <cstdint>
#include <memory>

#include "mesh.h"
#include "se3_space.h"

namespace rsec {

class CollisionWorld {
 public:
  // The robot mesh must already be centred as the scenario wants it placed.
  CollisionWorld(const TriangleMesh& robot, const TriangleMesh& environment, Bounds bounds);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // In bounds and no contact between robot and environment. Thread-safe.
  bool isValid(const State& s) const;
  // Distance from the robot at s to the nearest obstacle (0 in contact). Thread-safe.
  double clearance(const State& s) const;

  std::uint64_t checkCount() const { return checks_.load(std::memory_order_relaxed); }
  const Bounds& bounds() const { return bounds_; }
  std::size_t robotTriangles() const { return robot_triangles_; }
  std::size_t environmentTriangles() const { return environment_triangles_; }

 private:
  struct Models;
  std::unique_ptr<const Models> models_;
  Bounds bounds_;
  std::size_t robot_triangles_;
  std::size_t environment_triangles_;
  mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace rsec
