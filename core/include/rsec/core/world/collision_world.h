#pragma once
// The robot and its environment as immutable FCL BVH models, shared by all
// threads. A check builds the robot's transform on the stack and asks a
// distance grid of the environment first (detail::DistanceGrid: where the
// robot's balls are all clear of it, FCL is not asked); the grid fills
// itself on first use, deterministically, so any number of threads check at
// once (counts are kept by each LocalPlanner).
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "rsec/core/world/mesh.h"
#include "rsec/core/space/se3_space.h"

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
  // Why s is not valid ("out of bounds", "robot - world"); empty when it is.
  std::string whyInvalid(const State& s) const;
  // Distance from the robot at s to the nearest obstacle (0 in contact). Thread-safe.
  double clearance(const State& s) const;
  // A lower bound on clearance(s) within a factor 1 + rel_err of it, found
  // with less BVH traversal (FCL prunes a pair of volumes once it cannot
  // bring the distance below 1/(1 + rel_err) of the best found). At most
  // `enough`: a caller that needs no more is answered sooner where the robot
  // is farther than that from everything. Thread-safe.
  double clearanceLowerBound(const State& s, double rel_err,
                             double enough = std::numeric_limits<double>::infinity()) const;

  // At least the largest distance any robot point travels along the
  // interpolated motion from a to b, and the lag of OMPL's interpolation
  // (SE3Space::displacementBound, rotationLag).
  double displacementBound(const State& a, const State& b) const {
    return SE3Space::displacementBound(a, b, robot_radius_);
  }
  double rotationLag(const State& a, const State& b) const { return SE3Space::rotationLag(a, b, robot_radius_); }
  // Largest distance of a robot vertex from the robot frame's origin.
  double robotRadius() const { return robot_radius_; }
  const Bounds& bounds() const { return bounds_; }
  std::size_t robotTriangles() const { return robot_triangles_; }
  std::size_t environmentTriangles() const { return environment_triangles_; }

 private:
  struct Models;
  std::unique_ptr<const Models> models_;
  Bounds bounds_;
  std::size_t robot_triangles_;
  std::size_t environment_triangles_;
  double robot_radius_ = 0;
};

}  // namespace rsec
