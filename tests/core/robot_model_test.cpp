// Forward kinematics, the tree's checks and the displacement bound, on a
// planar arm of boxes whose poses are known.
#include <gtest/gtest.h>

#include "robots.h"
#include "rsec/core/base/random.h"
#include "rsec/core/robot/robot_model.h"

namespace rsec {
namespace {

using test::joint;
using test::kPi;
using test::planarArm;
using test::q3;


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

}  // namespace
}  // namespace rsec
