#pragma once
// A planar arm of boxes whose poses are known, for the robot tests.
#include <numbers>

#include "rsec/core/robot/robot_model.h"
#include "rsec/core/world/mesh.h"

namespace rsec::test {

constexpr double kPi = std::numbers::pi;

inline RobotJoint joint(std::string name, JointType type, int parent, int child, Eigen::Vector3d at, Eigen::Vector3d axis,
                 double lower, double upper) {
  RobotJoint j;
  j.name = std::move(name);
  j.type = type;
  j.parent = parent;
  j.child = child;
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  j.origin.translation() = at;
  return j;
}

// base, two unit arms turning about z, and a slider along the second arm.
inline RobotModel planarArm() {
  std::vector<RobotLink> links{{"base", makeBox({-0.2, -0.2, 0}, {0.2, 0.2, 0.1}), {}},
                               {"arm1", makeBox({0, -0.02, -0.02}, {1, 0.02, 0.02}), {}},
                               {"arm2", makeBox({0, -0.02, -0.02}, {1, 0.02, 0.02}), {}},
                               {"slider", makeBox({0, -0.05, -0.05}, {0.1, 0.05, 0.05}), {}}};
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), x = Eigen::Vector3d::UnitX();
  // Given out of order: the model orders them from the root.
  std::vector<RobotJoint> joints{joint("j3", JointType::kPrismatic, 2, 3, {1, 0, 0}, 2 * x, 0, 0.5),
                                 joint("j1", JointType::kRevolute, 0, 1, {0, 0, 0.1}, z, -kPi, kPi),
                                 joint("j2", JointType::kRevolute, 1, 2, {1, 0, 0}, z, -3.1, 3.1)};
  return RobotModel("planar", std::move(links), std::move(joints));
}

inline JointState q3(double a, double b, double c) { return (JointState(3) << a, b, c).finished(); }

}  // namespace rsec::test
