// The robot collision world on the planar arm: the environment, the link
// pairs an SRDF leaves checked, and clearances that certify motions.
#include <gtest/gtest.h>

#include "robots.h"
#include "rsec/core/base/random.h"
#include "rsec/core/robot/robot_collision_world.h"

namespace rsec {
namespace {

using test::kPi;
using test::planarArm;
using test::q3;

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

// Each link pair is asked only up to the least distance found so far: the
// clearance is the same, and a query asked up to a bound is it up to the bound.
TEST(RobotCollisionWorld, AClearanceAskedUpToABoundIsTheClearanceUpToIt) {
  const RobotCollisionWorld world(planarArm(), makeBox({1.2, -0.4, 0}, {1.4, 0.4, 0.3}), {});
  Rng rng(6);
  int capped = 0;
  for (int n = 0; n < 200; ++n) {
    const JointState q = world.limits().sampleUniform(rng);
    const double exact = world.clearance(q);
    for (const double enough : {0.01, 0.1, 1.0}) {
      const double wanted = std::min(exact, enough);
      capped += exact > enough;
      EXPECT_EQ(world.clearanceLowerBound(q, 0.0, enough), wanted);
      const double bound = world.clearanceLowerBound(q, 0.5, enough);
      EXPECT_LE(bound, wanted);
      EXPECT_GE(bound, wanted / 1.5 * (1 - 1e-12));
    }
  }
  EXPECT_GT(capped, 50);
}

}  // namespace
}  // namespace rsec
