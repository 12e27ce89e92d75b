// The contractibility checker: which motions it checks first (a suspect, then
// the least certified), and that the order never changes its verdict.
#include "rsec/core/detail/contractibility.h"

#include <gtest/gtest.h>

#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;

using test::at;

// u, v and p = their midpoint; far neighbour a has a free motion, near
// neighbour b a blocked one. Longest first, b is the second motion checked;
// as the suspect it is the first, and the answer is the same.
TEST(ContractibilityChecker, ASuspectIsCheckedFirst) {
  const Scenario s = test::flatWorld({{{0.5, -1.3, -1}, {1.5, -1.0, 1}}});
  Roadmap g;
  for (const State& x : {at(0, 0), at(2, 0), at(1, 8), at(1, -2)}) g.addVertex(x);  // u v a b
  g.addEdge(0, 1), g.addEdge(0, 2), g.addEdge(1, 3);
  const LocalPlanner planner(s.space, *s.world);
  const ContractibilityChecker checker(planner, kSerial, 100.0);
  const std::vector<double> radius(g.idBound(), 0.0);
  const Candidate c{0, 1, at(1, 0)};
  CheckStats farthest_first, suspect_first;
  const Verdict plain = checker.check(g, {radius, {}}, c, farthest_first);
  const Verdict hinted = checker.check(g, {radius, {}}, c, suspect_first, VertexId{3});
  EXPECT_EQ(plain.result, CheckResult::MotionBlocked);
  EXPECT_EQ(hinted.result, CheckResult::MotionBlocked);
  EXPECT_EQ(plain.blocker, VertexId{3});
  EXPECT_EQ(hinted.blocker, VertexId{3});
  EXPECT_EQ(farthest_first.motion_checks, 2u);
  EXPECT_EQ(suspect_first.motion_checks, 1u);
}

// From p, a is 8 away and b 2. Without clearances a's motion goes first;
// once a's clearance certifies more of its motion than b's does of b's, b's
// motion is the longer uncertified one and goes first.
TEST(ContractibilityChecker, TheLeastCertifiedMotionIsCheckedFirst) {
  const Scenario s = test::flatWorld({});
  Roadmap g;
  for (const State& x : {at(0, 0), at(2, 0), at(1, 8), at(1, -2)}) g.addVertex(x);  // u v a b
  const LocalPlanner planner(s.space, *s.world);
  const ContractibilityChecker checker(planner, kSerial, 100.0);
  const std::vector<double> radius(g.idBound(), 0.0);
  const std::vector<VertexId> both{2, 3};
  EXPECT_EQ(checker.checkOrder(g, {radius, {}}, at(1, 0), both), (std::vector<VertexId>{2, 3}));
  const std::vector<double> clearance{0.0, 0.0, 3.5, 0.1};  // 8 - 2·3.5 < 2 - 2·0.1
  EXPECT_EQ(checker.checkOrder(g, {radius, clearance}, at(1, 0), both), (std::vector<VertexId>{3, 2}));
  EXPECT_EQ(checker.checkOrder(g, {radius, clearance}, at(1, 0), both, VertexId{2}), (std::vector<VertexId>{2, 3}));
}

}  // namespace
}  // namespace rsec
