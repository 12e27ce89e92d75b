// The collision world on a tiny hand-made world: poses, rotation,
// clearance, and each planner counting its own checks.
#include <gtest/gtest.h>

#include "rsec/core/motion/local_planner.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

// A thin wall across x = 0, from y = -5 to 5 (the world's bounds are ±10).
Scenario wallWorld() { return test::flatWorld({{{-0.1, -5, -1}, {0.1, 5, 1}}}); }

TEST(CollisionWorld, KnownFreeAndCollidingPoses) {
  const Scenario s = wallWorld();
  EXPECT_TRUE(s.world->isValid(at(-3, 0)));
  EXPECT_TRUE(s.world->isValid(at(0, 7)));
  EXPECT_FALSE(s.world->isValid(at(0, 0)));
  EXPECT_FALSE(s.world->isValid(at(0.35, 0)));  // robot half-size 0.3 reaches the wall
  EXPECT_FALSE(s.world->isValid(at(11, 0)));     // out of bounds
}

TEST(CollisionWorld, RotationMovesTheRobot) {
  // A long robot (half length 1) next to the wall: it collides only when turned towards it.
  TriangleMesh rod = makeBox({-1, -0.05, -0.05}, {1, 0.05, 0.05});
  const Bounds b{{-10, -10, -1}, {10, 10, 1}};
  const CollisionWorld world(rod, makeBox({-0.1, -5, -1}, {0.1, 5, 1}), b);
  State s = at(0, 6);
  EXPECT_TRUE(world.isValid(s));
  s.t.y() = 5.5;
  EXPECT_TRUE(world.isValid(s));
  s.q = Eigen::Quaterniond(Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(world.isValid(s));
}

TEST(CollisionWorld, PlannersCountTheirOwnChecksAndClearanceIsMeasured) {
  const Scenario s = wallWorld();
  const LocalPlanner one(s.space, *s.world), other(s.space, *s.world);
  one.isValid(at(-3, 0));
  one.isValid(at(3, 0));
  other.clearance(at(3, 0));
  EXPECT_EQ(one.counts().collision, 2u);
  EXPECT_EQ(one.counts().distance, 0u);
  EXPECT_EQ(other.counts().collision, 0u);
  EXPECT_EQ(other.counts().distance, 1u);
  EXPECT_NEAR(s.world->clearance(at(-3, 0)), 3 - 0.1 - 0.3, 1e-6);
  EXPECT_DOUBLE_EQ(s.world->clearance(at(0, 0)), 0.0);
}

TEST(CollisionWorld, RefusesAMeshWithoutTriangles) {
  const Bounds b{{-1, -1, -1}, {1, 1, 1}};
  EXPECT_THROW(CollisionWorld(TriangleMesh{}, makeBox({0, 0, 0}, {1, 1, 1}), b), std::invalid_argument);
}

}  // namespace
}  // namespace rsec
