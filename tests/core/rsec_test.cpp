// RSEC's loop: contractions, re-insertion and priorities on hand-made cases,
// and the guarantees on PRM* roadmaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>
#include <utility>

#include "rsec/core/contraction/attempt_profile.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/base/settings_error.h"
#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;

using test::at;

RsecSettings absoluteDrift(const Scenario& s, double bound) {
  RsecSettings st;
  st.drift = bound / s.diagonal();
  st.point = ContractionPoint::Midpoint;
  return st;
}

// want sorted; a vertex's ancestors are a set, kept in merge order.
bool hasVertexWithAncestors(const Roadmap& g, std::vector<VertexId> want) {
  for (VertexId v : g.vertexIds()) {
    std::vector<VertexId> have(g.ancestors(v).begin(), g.ancestors(v).end());
    std::ranges::sort(have);
    if (have == want) return true;
  }
  return false;
}

TEST(Rsec, AnObstacleBlocksAContraction) {
  const auto run = [](const std::vector<test::Box>& obstacles) {
    const Scenario s = test::flatWorld(obstacles);
    Roadmap g;
    g.addVertex(at(0, 0));
    g.addVertex(at(3, 0));
    g.addVertex(at(1.5, 9));
    g.addEdge(0, 1), g.addEdge(0, 2), g.addEdge(1, 2);
    Rsec rsec(s, absoluteDrift(s, 1.6), kSerial);
    return rsec.run(std::move(g));
  };
  // Free space: (0,1) goes to (1.5, 0); then the pair is beyond the drift bound of 1.6.
  EXPECT_TRUE(hasVertexWithAncestors(run({}), {0, 1}));
  // A block between (1.5, 0) and (1.5, 9) leaves (u, v) alone (its own edges stay clear).
  const Roadmap blocked = run({{{1.35, 3, -1}, {1.65, 5, 1}}});
  EXPECT_FALSE(hasVertexWithAncestors(blocked, {0, 1}));
}

// The case of the paper's Fig. 3: (v3, v4) fails because the new edge to v8
// would hit an obstacle; once (v7, v8) is contracted, a retry of (v3, v4) succeeds.
Roadmap fig3Run(Reinsertion reinsert, RsecStats& stats) {
  const Scenario s = test::flatWorld({{{4.5, 3.6, -1}, {6.0, 5.4, 1}}});
  Roadmap g;
  for (const State& p : {at(0, 0), at(6, 0), at(7.5, -9), at(7.5, 9)}) g.addVertex(p);  // v3 v4 v7 v8
  g.addEdge(0, 1), g.addEdge(1, 3), g.addEdge(2, 3);
  // 9.15 admits v7,8 at (7.5, 0) but not a merge of v3,4 with v7,8.
  RsecSettings st = absoluteDrift(s, 9.15);
  st.reinsert = reinsert;
  st.redraws = 0;
  Rsec rsec(s, st, kSerial);
  Roadmap out = rsec.run(std::move(g));
  stats = rsec.stats();
  return out;
}

// Under either rule: the paper's retries when an end's neighbours change,
// the changed rule's when the blocker v8 goes (no re-draw needed).
TEST(Rsec, ReinsertionRetriesAnEdgeAfterItsNeighbourMoved) {
  for (Reinsertion rule : {Reinsertion::Paper, Reinsertion::Changed}) {
    RsecStats on;
    EXPECT_TRUE(hasVertexWithAncestors(fig3Run(rule, on), {0, 1})) << toString(rule);
    EXPECT_EQ(on.reinsertions, 1u);
  }
  RsecStats off;
  EXPECT_FALSE(hasVertexWithAncestors(fig3Run(Reinsertion::Off, off), {0, 1}));
  EXPECT_EQ(off.reinsertions, 0u);
}

// deg_sum orders by the current graph: contracting X = (x1, x2) lowers the
// degrees of both ends of A = (a, b) (their common neighbours), so A (key 8,
// then 6) goes before B = (c, d) (key 7). Every other edge is too long for the
// drift bound, so only X, A and B can contract.
TEST(Rsec, PrioritiesFollowTheCurrentDegrees) {
  const Scenario s = test::flatWorld({});
  Roadmap g;
  for (const State& p : {at(-8, 0), at(-7.5, 0), at(-2, 0), at(-2, 0.6), at(-2, 6), at(-2, -6),  // x1 x2 a b e1 e2
                         at(5, 0), at(5, 0.7), at(9, 0), at(5, 6), at(5, -6), at(9, 3), at(1, 3)})  // c d f1 f2 f3 g1 g2
    g.addVertex(p);
  for (auto [u, v] : {std::pair{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {2, 4}, {3, 5},  // X, A and around
                      {6, 7}, {6, 8}, {6, 9}, {6, 10}, {7, 11}, {7, 12}})                        // B and leaves
    g.addEdge(static_cast<VertexId>(u), static_cast<VertexId>(v));
  std::vector<std::pair<VertexId, VertexId>> order;
  Rsec rsec(s, absoluteDrift(s, 1.0), kSerial);
  rsec.run(std::move(g), {}, [&](const Roadmap&, const AttemptRecord& a) {
    if (a.contracted) order.emplace_back(std::min(a.u, a.v), std::max(a.u, a.v));
  });
  const std::vector<std::pair<VertexId, VertexId>> want{{0, 1}, {2, 3}, {6, 7}};
  EXPECT_EQ(order, want);
}

class RsecOnPrm : public ::testing::TestWithParam<std::tuple<EdgeOrder, ContractionPoint>> {
 protected:
  // A 3D world: a wall with a window, and a pillar; a cube robot of side 0.6.
  Scenario scenario = test::boxWorld(Bounds{{-10, -10, -10}, {10, 10, 10}},
                                     {{{-0.5, -10, -10}, {0.5, -2, 10}},
                                      {{-0.5, 2, -10}, {0.5, 10, 10}},
                                      {{4, -1, -10}, {6, 1, 10}}},
                                     0.3);
  Roadmap prm(std::size_t n = 250) {
    PrmSettings st;
    st.vertices = n;
    return PrmStar(scenario, st, kSerial).build();
  }
  // The parameter's order and point, at a drift that contracts most edges.
  RsecSettings settings() const {
    RsecSettings st;
    st.drift = 0.2;
    std::tie(st.order, st.point) = GetParam();
    return st;
  }
};

TEST_P(RsecOnPrm, KeepsEveryGuarantee) {
  const Roadmap original = prm();
  const RsecSettings st = settings();
  Rsec rsec(scenario, st, kSerial);
  const Roadmap sparse = rsec.run(original);
  EXPECT_LT(sparse.vertexCount(), original.vertexCount());
  EXPECT_LT(sparse.edgeCount(), original.edgeCount());
  EXPECT_LE(componentCount(sparse), componentCount(original));
  EXPECT_EQ(sparse.vertexCount() + rsec.stats().contractions, original.vertexCount());
  EXPECT_LE(rsec.stats().attempts, rsec.stats().queued);
  // Drift bound, collision-free edges and vertices, no self-loops or
  // duplicates, ancestors a partition of the originals: all re-checked.
  const auto problems = checkRoadmap(scenario, sparse, kSerial,
                                     {true, st.drift * scenario.diagonal()});
  EXPECT_TRUE(problems.empty()) << problems.front();
}

// A contraction joins p to every neighbour of u and v, so the sparse
// roadmap's edges are the quotient of the original's under the partition its
// vertices' ancestors make: two vertices are joined exactly when an
// original edge joins an ancestor of one to an ancestor of the other
// (docs/OMPL.md reads the edges per kept vertex from this).
TEST_P(RsecOnPrm, TheEdgesAreTheQuotientOfTheOriginalsEdges) {
  const Roadmap original = prm();
  const Roadmap sparse = Rsec(scenario, settings(), kSerial).run(original);
  std::vector<VertexId> holder(original.vertexCount(), kNoVertex);
  for (VertexId v : sparse.vertexIds())
    for (VertexId a : sparse.ancestors(v)) holder[a] = v;
  std::set<std::pair<VertexId, VertexId>> quotient, edges;
  original.forEachEdge([&](VertexId a, VertexId b, double) {
    if (holder[a] != holder[b]) quotient.emplace(std::minmax(holder[a], holder[b]));
  });
  sparse.forEachEdge([&](VertexId u, VertexId v, double) { edges.emplace(std::minmax(u, v)); });
  EXPECT_LT(sparse.edgeCount(), original.edgeCount());
  EXPECT_EQ(edges, quotient);
}

INSTANTIATE_TEST_SUITE_P(AllOrdersAndPoints, RsecOnPrm,
                         ::testing::Combine(::testing::Values(EdgeOrder::DegSum, EdgeOrder::Fifo,
                                                              EdgeOrder::Compressibility, EdgeOrder::Clearance,
                                                              EdgeOrder::MotionClearance),
                                            ::testing::Values(ContractionPoint::Random, ContractionPoint::Midpoint,
                                                              ContractionPoint::Endpoint)));

// The paper's clearance order ranks an edge by the least clearance along
// its motion, the ends' order by theirs: an edge that passes close over a
// box between two clear ends comes first in the one and last in the other.
TEST(RsecClearance, TheMotionClearanceOrderRanksTheMotionNotItsEnds) {
  const Scenario s = test::boxWorld(Bounds{{-10, -10, -10}, {10, 10, 10}}, {{{-1, -1, -1}, {1, 1, 1}}}, 0.3);
  Roadmap g{SE3Metric()};
  const auto at = [](double x, double y) { return State{Eigen::Vector3d(x, y, 0), Eigen::Quaterniond::Identity()}; };
  const VertexId over_a = g.addVertex(at(-5, 1.6)), over_b = g.addVertex(at(5, 1.6));   // clear ends, 0.3 above the box
  const VertexId beside_a = g.addVertex(at(-2.5, 4)), beside_b = g.addVertex(at(-2.5, 6));  // less clear ends, a clear motion
  g.addEdge(over_a, over_b);
  g.addEdge(beside_a, beside_b);
  const auto firstTried = [&](EdgeOrder order) {
    RsecSettings st;
    st.drift = 0.5;  // wide enough that no edge is ruled out untried
    st.order = order;
    std::optional<VertexId> first;
    const BasicAttemptObserver<Roadmap> observe = [&](const auto&, const AttemptRecord& r) {
      if (!first) first = std::min(r.u, r.v);
    };
    Rsec(s, st, kSerial).run(g, {}, observe);
    return first.value_or(kNoVertex);
  };
  EXPECT_EQ(firstTried(EdgeOrder::Clearance), over_a);
  EXPECT_EQ(firstTried(EdgeOrder::MotionClearance), beside_a);
}

// With a point that does not depend on the try, a retry whose refusal's
// cause stands can only fail again: under the paper's rule, every edge
// contracted after failing had lost its blocker. The changed rule skips the
// hopeless retries: far fewer attempts for about the same compression.
TEST_F(RsecOnPrm, ARetryOfAFixedPointPassesOnlyOnceItsBlockerWent) {
  const Roadmap original = prm();
  RsecSettings st;
  st.drift = 0.2;
  st.point = ContractionPoint::Midpoint;
  AttemptProfile profile;
  Rsec paper(scenario, st, kSerial);
  const Roadmap a = paper.run(original, {}, [&](const Roadmap& g, const AttemptRecord& r) { profile.record(g, r); });
  EXPECT_GT(profile.changed(AttemptProfile::kBlockerGone), 0u);
  for (auto c : {AttemptProfile::kAfterDrift, AttemptProfile::kAfterPoint, AttemptProfile::kBlockerStayed})
    EXPECT_EQ(profile.changed(c), 0u) << AttemptProfile::name(c);
  st.reinsert = Reinsertion::Changed;
  Rsec changed(scenario, st, kSerial);
  const Roadmap b = changed.run(original);
  EXPECT_LT(changed.stats().attempts, paper.stats().attempts / 2) << paper.stats().attempts;
  EXPECT_NEAR(roadmapSize(b) / roadmapSize(a), 1.0, 0.1);
}

TEST_F(RsecOnPrm, LargerDriftCompressesMore) {
  const Roadmap original = prm();
  double previous = 0;
  for (double drift : {0.05, 0.2, 0.8}) {
    RsecSettings st;
    st.drift = drift;
    const Roadmap sparse = Rsec(scenario, st, kSerial).run(original);
    const double compression = roadmapSize(original) / roadmapSize(sparse);
    EXPECT_GT(compression, previous) << "drift " << drift;
    previous = compression;
  }
}

TEST_F(RsecOnPrm, SameSeedSameResultOtherSeedOther) {
  const Roadmap original = prm(150);
  const auto run = [&](std::uint64_t seed) {
    RsecSettings st;
    st.drift = 0.3;
    st.seed = seed;
    return Rsec(scenario, st, kSerial).run(original).compacted();
  };
  const Roadmap a = run(5), b = run(5), c = run(6);
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  for (VertexId v = 0; v < a.idBound(); ++v) EXPECT_EQ(a.state(v).t, b.state(v).t);
  bool differs = a.vertexCount() != c.vertexCount();
  for (VertexId v = 0; !differs && v < a.idBound(); ++v) differs = a.state(v).t != c.state(v).t;
  EXPECT_TRUE(differs);
}

TEST_F(RsecOnPrm, StopsAtTheTargetCompression) {
  const Roadmap original = prm(150);
  RsecSettings st;
  st.drift = 1.0;
  st.target_compression = 2.0;
  Rsec rsec(scenario, st, kSerial);
  const Roadmap sparse = rsec.run(original);
  EXPECT_TRUE(rsec.stats().stopped_early);
  const double compression = roadmapSize(original) / roadmapSize(sparse);
  EXPECT_GE(compression, 2.0);
  EXPECT_LT(compression, 2.5);
}

}  // namespace
}  // namespace rsec
