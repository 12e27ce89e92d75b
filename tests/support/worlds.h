#pragma once
// Tiny hand-made worlds for tests: box obstacles and a cube robot, built in
// memory so each test states its geometry where it is used.
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/world/scenario.h"

namespace rsec::test {

using Box = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

// Mesh collision detects crossing surfaces, not containment: keep the robot
// larger than the motion resolution (0.28 in a world of diagonal 28).
inline Scenario boxWorld(const Bounds& bounds, const std::vector<Box>& obstacles, double robot_half = 0.3) {
  TriangleMesh env = makeBox(Eigen::Vector3d::Constant(1e3), Eigen::Vector3d::Constant(1e3 + 1));  // far away: a world may be empty
  for (const auto& [lo, hi] : obstacles) env.append(makeBox(lo, hi));
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(robot_half);
  return Scenario{"test", "test.cfg", 42, SE3Space(bounds), std::make_unique<CollisionWorld>(makeBox(-r, r), env, bounds),
                  State{}, State{}};
}

// A flat world, [-10, 10]^2 x [-1, 1], with the given obstacles.
inline Scenario flatWorld(const std::vector<Box>& obstacles) {
  return boxWorld(Bounds{{-10, -10, -1}, {10, 10, 1}}, obstacles);
}

inline State at(double x, double y, double z = 0) {
  State s;
  s.t = {x, y, z};
  return s;
}

}  // namespace rsec::test
