// OMPL's PathSimplifier on an rsec path: shorter or as long, valid, its
// ends kept, and the same for a seed.
#include "rsec/core/ompl/path_simplifier.h"

#include <gtest/gtest.h>

#include "rsec/core/motion/local_planner.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

double lengthOf(const std::vector<State>& path) {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += SE3Metric::distance(path[i - 1], path[i]);
  return l;
}

TEST(PathSimplifier, AZigZagBesideAWallBecomesShorterAndStaysValid) {
  const Scenario s = test::flatWorld({{{-0.1, -5, -1}, {0.1, 5, 1}}});
  const std::vector<State> zigzag{at(-6, 7), at(-4, 9), at(-2, 6.5), at(0, 9), at(2, 6.5), at(4, 9), at(6, 7)};
  const LocalPlanner planner(s.space, *s.world);
  for (std::size_t i = 1; i < zigzag.size(); ++i) ASSERT_TRUE(planner.motionValid(zigzag[i - 1], zigzag[i]));
  const auto simplified = simplifyPath(s, zigzag, 3);
  ASSERT_GE(simplified.size(), 2u);
  EXPECT_LT(lengthOf(simplified), lengthOf(zigzag));
  EXPECT_TRUE(simplified.front().t.isApprox(zigzag.front().t));
  EXPECT_TRUE(simplified.back().t.isApprox(zigzag.back().t));
  for (std::size_t i = 1; i < simplified.size(); ++i) EXPECT_TRUE(planner.motionValid(simplified[i - 1], simplified[i]));
  const auto again = simplifyPath(s, zigzag, 3);
  ASSERT_EQ(again.size(), simplified.size());
  for (std::size_t i = 0; i < again.size(); ++i) EXPECT_TRUE(again[i].t == simplified[i].t) << i;
}

}  // namespace
}  // namespace rsec
