// OMPL's RRTConnect on rsec scenarios: a rigid body around a wall, and an
// arm whose first joint is continuous (planned in a compound of bounded
// lines and SO(2)); every state of the answer valid, the simplified path no
// longer than the raw one.
#include "rsec/core/ompl/rrt_connect.h"

#include <gtest/gtest.h>

#include "robots.h"
#include "rsec/core/motion/local_planner.h"
#include "rsec/core/robot/robot_collision_world.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

template <class Space, class State>
double lengthOf(const Space& space, const std::vector<State>& path) {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += space.distance(path[i - 1], path[i]);
  return l;
}

TEST(RrtConnect, ARigidBodyGoesAroundTheWall) {
  const Scenario s = test::flatWorld({{{-0.1, -5, -1}, {0.1, 5, 1}}});
  const auto r = solveRrtConnect(s, at(-3, 0), at(3, 0), 10.0, 3);
  ASSERT_TRUE(r.solved);
  EXPECT_GT(r.collision_checks, 0u);
  EXPECT_TRUE(r.raw.front().t.isApprox(at(-3, 0).t));
  EXPECT_TRUE(r.simplified.back().t.isApprox(at(3, 0).t));
  EXPECT_LE(lengthOf(s.space, r.simplified), lengthOf(s.space, r.raw) + 1e-9);
  const LocalPlanner planner(s.space, *s.world);
  for (std::size_t i = 1; i < r.simplified.size(); ++i)
    EXPECT_TRUE(planner.motionValid(r.simplified[i - 1], r.simplified[i])) << i;
}

TEST(RrtConnect, AContinuousJointIsPlannedOnItsCircle) {
  std::vector<RobotLink> links = test::planarArm().links();
  std::vector<RobotJoint> joints = test::planarArm().joints();
  for (RobotJoint& j : joints)
    if (j.name == "j1") j.type = JointType::kContinuous;
  RobotModel robot("planar", std::move(links), std::move(joints));
  const TriangleMesh wall = makeBox({1.5, -0.1, 0}, {1.7, 0.1, 0.3});
  auto world = std::make_unique<RobotCollisionWorld>(std::move(robot), wall, std::vector<std::pair<int, int>>{});
  JointSpace space(world->robot().jointLimits());
  const JointState start = test::q3(3.0, 0, 0), goal = test::q3(-3.0, 0, 0);
  const RobotScenario s{"arm", "arm.cfg", 1, space, std::move(world), start, goal};
  ASSERT_TRUE(s.space.joints()[0].continuous);
  const auto r = solveRrtConnect(s, start, goal, 10.0, 1);
  ASSERT_TRUE(r.solved);
  for (const JointState& q : r.simplified) EXPECT_TRUE(s.world->isValid(q));
  EXPECT_NEAR(r.simplified.back()[0], -3.0, 1e-9);
  EXPECT_LE(lengthOf(s.space, r.simplified), lengthOf(s.space, r.raw) + 1e-9);
}

}  // namespace
}  // namespace rsec
