// Forward kinematics, the tree's checks, the displacement bound and the
// robot collision world, on a planar arm of boxes whose poses are known.
#include <gtest/gtest.h>

#include <numbers>

#include "rsec/core/robot_collision_world.h"
#include "rsec/core/robot_model.h"

namespace rsec {
namespace {

constexpr double kPi = std::numbers::pi;

RobotJoint joint(std::string name, JointType type, int parent, int child, Eigen::Vector3d at, Eigen::Vector3d axis,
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
RobotModel planarArm() {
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

JointState q3(double a, double b, double c) { return (JointState(3) << a, b, c).finished(); }

TEST(RobotModel, PlacesEveryLinkAlongTheTree) {
  const RobotModel robot = planarArm();
  ASSERT_EQ(robot.activeJoints().size(), 3u);
  EXPECT_EQ(robot.joints()[robot.activeJoints()[0]].name, "j1");
  EXPECT_EQ(robot.joints()[robot.activeJoints()[2]].name, "j3");
  const auto poses = robot.linkPoses(q3(kPi / 2, 0, 0.2));
  EXPECT_TRUE(poses[2].translation().isApprox(Eigen::Vector3d(0, 1, 0.1), 1e-12));
  EXPECT_TRUE(poses[3].translation().isApprox(Eigen::Vector3d(0, 2.2, 0.1), 1e-12));  // the axis is normalised
  const auto folded = robot.linkPoses(q3(0, kPi / 2, 0));
  EXPECT_TRUE(folded[3].translation().isApprox(Eigen::Vector3d(1, 1, 0.1), 1e-12));
  EXPECT_THROW(robot.linkPoses(JointState::Zero(2)), std::invalid_argument);
}

TEST(RobotModel, RefusesWhatIsNotOneTree) {
  const auto box = makeBox({0, 0, 0}, {1, 1, 1});
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const std::vector<RobotLink> three{{"a", box, {}}, {"b", box, {}}, {"c", box, {}}};
  const auto fixed = [&](int p, int c) { return joint("f", JointType::kFixed, p, c, {0, 0, 0}, z, 0, 0); };
  EXPECT_THROW(RobotModel("two roots", three, {fixed(0, 1)}), std::invalid_argument);
  EXPECT_THROW(RobotModel("two parents", three, {fixed(0, 2), fixed(1, 2), fixed(0, 1)}), std::invalid_argument);
  EXPECT_THROW(RobotModel("cycle", three, {fixed(1, 2), fixed(2, 1)}), std::invalid_argument);
  EXPECT_THROW(RobotModel("limits", three, {fixed(0, 1), joint("r", JointType::kRevolute, 1, 2, {0, 0, 0}, z, 1, 0)}),
               std::invalid_argument);
}

TEST(RobotModel, NoLinkPointMovesFartherThanTheDisplacementBound) {
  const RobotModel robot = planarArm();
  const JointSpace space(robot.jointLimits());
  Rng rng(11);
  for (int n = 0; n < 200; ++n) {
    const JointState a = space.sampleUniform(rng);
    const JointState b = n % 2 ? space.sampleUniform(rng) : space.interpolate(a, space.sampleUniform(rng), 0.05);
    const double bound = robot.displacementBound(space, a, b);
    const auto from = robot.linkPoses(a);
    double farthest = 0;
    for (int s = 1; s <= 20; ++s) {
      const auto at = robot.linkPoses(space.interpolate(a, b, s / 20.0));
      for (std::size_t l = 0; l < from.size(); ++l)
        for (const auto& v : robot.links()[l].collision.vertices) farthest = std::max(farthest, (at[l] * v - from[l] * v).norm());
    }
    EXPECT_LE(farthest, bound);
  }
}

TEST(RobotCollisionWorld, ChecksTheEnvironmentAndTheLinkPairsNotDisabled) {
  const TriangleMesh wall = makeBox({1.5, -0.1, 0}, {1.7, 0.1, 0.3});
  const RobotCollisionWorld world(planarArm(), wall, {});
  EXPECT_FALSE(world.isValid(q3(0, 0, 0)));          // the second arm runs through the wall
  EXPECT_TRUE(world.isValid(q3(kPi / 2, 0, 0)));
  EXPECT_FALSE(world.isValid(q3(kPi / 2, 3.05, 0)));  // folded back onto the base
  EXPECT_FALSE(world.isValid(q3(kPi / 2, 0, 0.6)));  // beyond the slider's limit
  EXPECT_EQ(world.clearance(q3(0, 0, 0)), 0.0);
  EXPECT_GT(world.clearance(q3(kPi / 2, 0, 0)), 0.0);
  // The links a joint joins are never checked; base and the second arm are.
  EXPECT_EQ(world.selfPairs(), (std::vector<std::pair<int, int>>{{0, 2}, {0, 3}, {1, 3}}));
  const RobotCollisionWorld lenient(planarArm(), wall, {{2, 0}, {0, 3}});
  EXPECT_TRUE(lenient.isValid(q3(kPi / 2, 3.05, 0)));
}

TEST(RobotCollisionWorld, MotionsShorterThanTheClearanceAreValid) {
  const RobotCollisionWorld world(planarArm(), makeBox({1.2, -0.4, 0}, {1.4, 0.4, 0.3}), {});
  const JointSpace& space = world.limits();
  const RobotModel& robot = world.robot();
  Rng rng(4);
  int certified = 0;
  for (int n = 0; n < 300; ++n) {
    const JointState a = space.sampleUniform(rng);
    const double c = world.clearance(a);
    if (c == 0.0) continue;
    const JointState b = space.interpolate(a, space.sampleUniform(rng), 0.03);
    if (robot.displacementBound(space, a, b) >= c || !space.inBounds(b)) continue;
    ++certified;
    for (int s = 1; s <= 10; ++s) EXPECT_TRUE(world.isValid(space.interpolate(a, b, s / 10.0)));
  }
  EXPECT_GT(certified, 20);
}

}  // namespace
}  // namespace rsec
