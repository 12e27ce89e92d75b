// The local planner on a tiny hand-made world: motions through a wall and
// beside it, every interior state checked, bisection order, cancellation.
#include <gtest/gtest.h>

#include "rsec/core/motion/local_planner.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

// A thin wall across x = 0, from y = -5 to 5 (the world's bounds are ±10).
Scenario wallWorld() { return test::flatWorld({{{-0.1, -5, -1}, {0.1, 5, 1}}}); }

TEST(LocalPlanner, MotionThroughAThinWallFailsAndAClearOnePasses) {
  const Scenario s = wallWorld();
  const LocalPlanner planner(s.space, *s.world);
  EXPECT_FALSE(planner.motionValid(at(-3, 0), at(3, 0)));
  EXPECT_TRUE(planner.motionValid(at(-3, 6), at(3, 6)));
  EXPECT_TRUE(planner.motionValid(at(-3, 0), at(-3, 4)));
}

TEST(LocalPlanner, ChecksEveryInteriorStateOfAClearMotion) {
  const Scenario s = wallWorld();
  const LocalPlanner planner(s.space, *s.world);
  const State a = at(-3, 6), b = at(3, 6);
  ASSERT_TRUE(planner.motionValid(a, b));
  EXPECT_EQ(planner.counts().collision, s.space.validSegmentCount(a, b) - 1);
}

TEST(LocalPlanner, BisectionFindsAWallInTheMiddleAtOnce) {
  const Scenario s = wallWorld();
  const LocalPlanner planner(s.space, *s.world);
  EXPECT_FALSE(planner.motionValid(at(-3, 0), at(3, 0)));
  EXPECT_EQ(planner.counts().collision, 1u);  // the midpoint is in the wall
}

TEST(LocalPlanner, StopsWhenCancelled) {
  const Scenario s = wallWorld();
  const LocalPlanner planner(s.space, *s.world);
  const std::atomic<bool> cancelled{true};
  EXPECT_FALSE(planner.motionValid(at(-3, 6), at(3, 6), &cancelled));
}

}  // namespace
}  // namespace rsec
