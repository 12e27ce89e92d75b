// The contractibility checker: which motions it checks first (a suspect, then
// the least certified), and that the order never changes its verdict.
#include "rsec/core/contraction/detail/contractibility.h"

#include <gtest/gtest.h>

#include <optional>

#include "rsec/core/prm/prm_star.h"
#include "rsec/core/contraction/rsec.h"

#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;

using test::at;

// u, v and p = their midpoint; far neighbour a has a free motion, near
// neighbour b a blocked one. Longest first, b's motion is screened second;
// as the suspect it is first, and the answer (and the blocker) is the same.
TEST(ContractibilityChecker, ASuspectIsCheckedFirst) {
  const Scenario s = test::flatWorld({{{0.5, -1.3, -1}, {1.5, -1.0, 1}}});
  Roadmap g;
  for (const State& x : {at(0, 0), at(2, 0), at(1, 8), at(1, -2)}) g.addVertex(x);  // u v a b
  g.addEdge(0, 1), g.addEdge(0, 2), g.addEdge(1, 3);
  const std::vector<double> radius(g.idBound(), 0.0);
  const Candidate c{0, 1, at(1, 0)};
  const auto check = [&](std::optional<VertexId> suspect, std::uint64_t& collision_checks) {
    const LocalPlanner planner(s.space, *s.world);
    CheckStats stats;
    const Verdict v = ContractibilityChecker(planner, kSerial, 100.0).check(g, {radius, {}}, c, stats, suspect);
    EXPECT_EQ(stats.screen_refutations, 1u);  // the blocked motion is blocked at its middle
    collision_checks = planner.counts().collision;
    return v;
  };
  std::uint64_t farthest_first = 0, suspect_first = 0;
  const Verdict plain = check(std::nullopt, farthest_first);
  const Verdict hinted = check(VertexId{3}, suspect_first);
  EXPECT_EQ(plain.result, CheckResult::MotionBlocked);
  EXPECT_EQ(hinted.result, CheckResult::MotionBlocked);
  EXPECT_EQ(plain.blocker, VertexId{3});
  EXPECT_EQ(hinted.blocker, VertexId{3});
  EXPECT_LT(suspect_first, farthest_first);  // p's check, then b's middle
  EXPECT_EQ(suspect_first, 2u);
}

// Blocked motions everywhere: the blocker reported is the first blocked one
// in check order, at any thread count (what the changed rule keys on).
TEST(ContractibilityChecker, TheBlockerIsTheFirstBlockedMotionInOrder) {
  const Scenario s = test::flatWorld({{{-9, -9.5, -1}, {9, -9, 1}}});  // a wall below
  Roadmap g;
  g.addVertex(at(0, 0)), g.addVertex(at(0.2, 0));
  for (int i = 0; i < 12; ++i) g.addVertex(at(-6 + i, -9.8)), g.addEdge(0, static_cast<VertexId>(2 + i));
  g.addEdge(0, 1);
  const std::vector<double> radius(g.idBound(), 0.0);
  const LocalPlanner planner(s.space, *s.world);
  const ContractibilityChecker checker(planner, kSerial, 100.0);
  CheckStats stats;
  const Candidate c{0, 1, at(0.1, 0)};
  const auto order = checker.checkOrder(g, {radius, {}}, c.p, g.neighborUnion(0, 1));
  EXPECT_EQ(checker.check(g, {radius, {}}, c, stats).blocker, order.front());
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

// An edge whose ends hold ancestors more than twice the bound apart is never
// contractible: no point along it (nor anywhere) is within the bound of every
// ancestor. Checked on a contracted roadmap against a tighter bound, so that
// many edges are apart, at points all along each edge.
TEST(ContractibilityChecker, EndsWhoseAncestorsAreApartNeverPassTheDriftTest) {
  const Scenario s = test::flatWorld({});
  PrmSettings prm;
  prm.vertices = 400;
  const Roadmap original = PrmStar(s, prm, kSerial).build();
  RsecSettings st;
  st.drift = 0.08;
  const Roadmap g = Rsec(s, st, kSerial).run(original);
  const double bound = 0.07 * s.diagonal();
  std::vector<double> radius(g.idBound(), 0.0);
  for (VertexId v : g.vertexIds()) radius[v] = ContractibilityChecker::ancestorRadius(g, g.ancestors(v), g.state(v));
  const LocalPlanner planner(s.space, *s.world);
  const ContractibilityChecker checker(planner, kSerial, bound);
  int apart = 0, kept = 0;
  for (VertexId u : g.vertexIds())
    for (const auto& n : g.neighbors(u)) {
      if (n.id < u) continue;
      if (!checker.ancestorsApart(g, {radius, {}}, u, n.id)) {
        ++kept;
        continue;
      }
      ++apart;
      for (int i = 0; i <= 20; ++i) {
        const State p = SE3Space::interpolate(g.state(u), g.state(n.id), i / 20.0);
        CheckStats stats;
        EXPECT_FALSE(checker.driftHolds(g, u, radius[u], p, stats) && checker.driftHolds(g, n.id, radius[n.id], p, stats))
            << u << "-" << n.id << " at " << i / 20.0;
      }
    }
  EXPECT_GT(apart, 20);
  EXPECT_GT(kept, 20);
}

}  // namespace
}  // namespace rsec
