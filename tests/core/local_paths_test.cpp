// Beyond the paper: the local paths a contraction is judged by,
// the relaxed contraction and the stretch guard, each against its invariant.
#include <gtest/gtest.h>

#include <random>

#include "rsec/core/contraction/detail/local_paths.h"
#include "rsec/core/graph/path_search.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/base/settings_error.h"
#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;
using test::at;

// Dijkstra over the whole graph (PathSearch with the goal's own state).
double shortest(const Roadmap& g, VertexId a, VertexId b) {
  PathSearch search(g);
  const PathEnd from[] = {{a, 0}}, to[] = {{b, 0}};
  return search.length(from, to, g.state(b)).value_or(kUnreached);
}

class LocalPathsOnPrm : public ::testing::Test {
 protected:
  Scenario scenario = test::boxWorld(Bounds{{-10, -10, -10}, {10, 10, 10}},
                                     {{{-0.5, -10, -10}, {0.5, -2, 10}}, {{4, -1, -10}, {6, 1, 10}}}, 0.3);
  Roadmap prm(std::size_t n) {
    PrmSettings st;
    st.vertices = n;
    return PrmStar(scenario, st, kSerial).build();
  }
};

// The view's distances are those of the graph Roadmap::contract makes, with
// or without some neighbours left unjoined.
TEST_F(LocalPathsOnPrm, TheViewsDistancesAreThoseOfTheContractedGraph) {
  const Roadmap g = prm(150);
  std::mt19937 rng(3);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const auto ids = g.vertexIds();
    const VertexId u = ids[rng() % ids.size()];
    if (g.degree(u) == 0) continue;
    const VertexId v = g.neighbors(u)[rng() % g.degree(u)].id;
    const State p = SE3Space::interpolate(g.state(u), g.state(v), 0.3);
    const auto all = g.neighborUnion(u, v);
    std::vector<VertexId> joined;  // odd trials leave about a quarter unjoined
    for (VertexId w : all)
      if (!(trial % 2 && rng() % 4 == 0)) joined.push_back(w);
    Roadmap after = g;
    const VertexId pid = after.contract(u, v, p, joined);
    const ContractedView view{g, u, v, p, joined};
    ASSERT_EQ(pid, view.pId());
    std::vector<VertexId> targets(all.begin(), all.end());
    targets.push_back(pid);
    const VertexId source = all[rng() % all.size()];
    const auto found = distancesAfter(view, source, targets);
    for (std::size_t k = 0; k < targets.size(); ++k, ++compared)
      EXPECT_NEAR(found[k], shortest(after, source, targets[k]), 1e-9) << "trial " << trial;
    const std::vector<VertexId> ends{u, v};
    const auto before = distancesBefore(view, source, ends);
    EXPECT_NEAR(before[0], shortest(g, source, u), 1e-9);
    EXPECT_NEAR(before[1], shortest(g, source, v), 1e-9);
  }
  EXPECT_GT(compared, 100);
}

// After every contraction the guard lets through, every two of p's
// neighbours are within max_stretch times their distance, or no farther
// apart than just before it: checked on all pairs by whole-graph searches.
TEST_F(LocalPathsOnPrm, TheStretchGuardsBoundHoldsOnEveryNeighbourPair) {
  const Roadmap original = prm(250);
  RsecSettings st;
  st.drift = 0.2;
  st.max_stretch = 1.1;
  Roadmap before = original;
  std::size_t pairs = 0, beyond = 0;
  Rsec rsec(scenario, st, kSerial);
  const Roadmap sparse = rsec.run(original, {}, [&](const Roadmap& g, const AttemptRecord& attempt) {
    if (!attempt.contracted) return;
    const auto nb = g.neighbors(attempt.p);
    for (std::size_t i = 0; i < nb.size(); ++i)
      for (std::size_t j = i + 1; j < nb.size(); ++j, ++pairs) {
        const VertexId a = nb[i].id, b = nb[j].id;
        const double now = shortest(g, a, b), bound = *st.max_stretch * SE3Space::distance(g.state(a), g.state(b));
        if (now <= bound + 1e-9) continue;
        ++beyond;
        EXPECT_LE(now, shortest(before, a, b) + 1e-9);
      }
    before = g;
  });
  EXPECT_GT(pairs, 1000u);
  EXPECT_GT(beyond, 0u);                         // pairs already longer than the bound were kept, not refused
  EXPECT_GT(rsec.stats().stretch_refusals, 0u);  // and the bound was reached: the test is not vacuous
  const auto problems = checkRoadmap(scenario, sparse, kSerial, {true, st.drift * scenario.diagonal()});
  EXPECT_TRUE(problems.empty()) << problems.front();
}

// Three vertices and a block between the midpoint of (0, 1) and vertex 2:
// the contraction of (0, 1) cannot join 2. Vertex 3 offers 2 a detour to
// the midpoint 1.415 times as long as its edge to 0.
Roadmap relaxedRun(std::size_t relax, double stretch, RsecStats& stats) {
  const Scenario s = test::flatWorld({{{1.35, 3, -1}, {1.65, 5, 1}}});
  Roadmap g;
  for (const State& x : {at(0, 0), at(3, 0), at(1.5, 9), at(-3, 6)}) g.addVertex(x);
  g.addEdge(0, 1), g.addEdge(0, 2), g.addEdge(1, 2), g.addEdge(2, 3), g.addEdge(0, 3);
  RsecSettings st;
  st.drift = 1.6 / s.diagonal();
  st.point = ContractionPoint::Midpoint;
  st.relax = relax;
  st.relax_stretch = stretch;
  Rsec rsec(s, st, kSerial);
  Roadmap out = rsec.run(std::move(g));
  stats = rsec.stats();
  const auto problems = checkRoadmap(s, out, kSerial, {true, 1.6});
  EXPECT_TRUE(problems.empty()) << problems.front();
  return out;
}

TEST(RelaxedContraction, LeavesABlockedNeighbourUnjoinedWhenItsDetourIsShortEnough) {
  RsecStats stats;
  const Roadmap relaxed = relaxedRun(1, 1.5, stats);
  EXPECT_EQ(relaxed.vertexCount(), 3u);
  EXPECT_EQ(stats.relaxed_contractions, 1u);
  EXPECT_EQ(stats.unjoined_neighbors, 1u);
  const VertexId p = 4;
  ASSERT_TRUE(relaxed.alive(p));
  EXPECT_FALSE(relaxed.hasEdge(p, 2));
  EXPECT_TRUE(relaxed.hasEdge(p, 3));
  // Too long a detour for 1.3, and no neighbour may be left at relax 0.
  EXPECT_EQ(relaxedRun(1, 1.3, stats).vertexCount(), 4u);
  EXPECT_EQ(stats.relax_refusals, 1u);
  EXPECT_EQ(relaxedRun(0, 1.5, stats).vertexCount(), 4u);
  EXPECT_EQ(stats.relaxed_contractions, 0u);
}

TEST_F(LocalPathsOnPrm, RelaxedContractionKeepsEveryGuarantee) {
  const Roadmap original = prm(250);
  RsecSettings st;
  st.drift = 0.1;
  const auto run = [&](std::size_t relax, RsecStats& stats) {
    st.relax = relax;
    Rsec rsec(scenario, st, kSerial);
    Roadmap out = rsec.run(original);
    stats = rsec.stats();
    return out;
  };
  RsecStats relaxed;
  const Roadmap b = run(2, relaxed);
  EXPECT_GT(relaxed.relaxed_contractions, 0u);
  EXPECT_EQ(componentCount(b), componentCount(original));
  const auto problems = checkRoadmap(scenario, b, kSerial, {true, st.drift * scenario.diagonal()});
  EXPECT_TRUE(problems.empty()) << problems.front();
}

}  // namespace
}  // namespace rsec
