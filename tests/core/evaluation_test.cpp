// Evaluation: path degradation, compression, answered share, connectivity.
#include <gtest/gtest.h>

#include <algorithm>

#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/base/settings_error.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

const SerialExecutor kSerial;

// A wall with a window: paths between the halves bend through it.
Scenario world() {
  return test::boxWorld(Bounds{{-10, -10, -10}, {10, 10, 10}},
                        {{{-0.5, -10, -10}, {0.5, -2, 10}}, {{-0.5, 2, -10}, {0.5, 10, 10}}}, 0.3);
}

class Evaluation : public ::testing::Test {
 protected:
  Scenario s = world();
  Roadmap g = [this] {
    PrmSettings st;
    st.vertices = 400;
    return PrmStar(s, st, kSerial).build();
  }();
  std::vector<Query> queries = drawQueries(s, 40, 1);
  std::vector<State> samples = drawConnectivitySamples(s, 100, 2);
};

TEST_F(Evaluation, ARoadmapAgainstItselfDegradesNothing) {
  const auto e = evaluateRoadmap(s, g, queries, samples, kSerial);
  EXPECT_GT(e.answered_share, 0.9);
  EXPECT_GT(e.connectivity, 0.9);
  const Comparison c = compare(e, e);
  EXPECT_DOUBLE_EQ(c.path_degradation, 1.0);
  EXPECT_DOUBLE_EQ(c.worst_query_ratio, 1.0);
  EXPECT_DOUBLE_EQ(c.compression, 1.0);
}

// Per-query figures over 20 queries both answer: query i has original
// length i + 1 and ratio 1 + i/100, except the shortest, which stretches 3x;
// query 20 only the original answers.
TEST(QueryStretch, PercentileWorstAndWorstOfTheLongerHalf) {
  RoadmapEvaluation original, sparse;
  for (int i = 0; i < 20; ++i) {
    const double ratio = i == 0 ? 3.0 : 1.0 + i / 100.0;
    original.lengths.push_back(i + 1.0), sparse.lengths.push_back((i + 1.0) * ratio);
  }
  original.lengths.push_back(5.0), sparse.lengths.push_back(std::nullopt);
  const Comparison c = compare(original, sparse);
  ASSERT_EQ(c.queries.size(), 20u);
  EXPECT_EQ(c.common_answered, 20u);
  EXPECT_EQ(c.queries[3].query, 3u);
  EXPECT_DOUBLE_EQ(c.queries[3].original, 4.0);
  EXPECT_DOUBLE_EQ(c.worst_query_ratio, 3.0);
  EXPECT_DOUBLE_EQ(c.worst_query_share, 1.0 / 10.5);  // the shortest of a mean of 10.5
  EXPECT_DOUBLE_EQ(c.p95_query_ratio, 1.0 + 19 / 100.0);  // rank 19 of 20: the 3.0 is above it
  EXPECT_DOUBLE_EQ(c.worst_long_query_ratio, 1.0 + 19 / 100.0);  // lengths >= the median 10: ratios 1.09 ... 1.19
}

// The same queries joined alike at 0.5 above each original length: 20 x 0.5
// of the 28.6 the sparse paths add.
TEST(QueryStretch, TheShareOfTheExcessThatJoiningAlikeCosts) {
  RoadmapEvaluation original, sparse;
  for (int i = 0; i < 20; ++i) {
    const double ratio = i == 0 ? 3.0 : 1.0 + i / 100.0;
    original.lengths.push_back(i + 1.0), sparse.lengths.push_back((i + 1.0) * ratio);
    sparse.joined_alike_lengths.push_back(i + 1.5);
  }
  const Comparison c = compare(original, sparse);
  ASSERT_TRUE(c.join_excess_share.has_value());
  EXPECT_NEAR(*c.join_excess_share, 10.0 / 28.6, 1e-12);
  EXPECT_DOUBLE_EQ(*c.queries[4].joined_alike, 5.5);
  EXPECT_FALSE(compare(sparse, sparse).join_excess_share) << "no excess, no share";
  original.refined_lengths = original.lengths, sparse.refined_lengths = sparse.lengths;
  const Comparison refined = compareRefined(original, sparse);
  EXPECT_FALSE(refined.join_excess_share) << "of raw paths only";
  EXPECT_FALSE(refined.queries[4].joined_alike);
}

// Against itself a roadmap's path is joined alike: its joins, and between its
// first and last vertex no longer than the path itself runs there.
TEST_F(Evaluation, ARoadmapJoinedAlikeIsNoLongerThanItsOwnPaths) {
  const RoadmapQuerier querier(s, g, kSerial);
  const auto alike = joinedAlikeLengths(s, g, g, queries, kSerial);
  ASSERT_EQ(alike.size(), queries.size());
  int answered = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const auto length = querier.shortestPath(queries[i]);
    ASSERT_EQ(alike[i].has_value(), length.has_value());
    if (!length) continue;
    ++answered;
    EXPECT_LE(*alike[i], *length * (1 + 1e-9));
    EXPECT_GE(*alike[i], SE3Space::distance(queries[i].start, queries[i].goal) - 1e-9);
  }
  EXPECT_GT(answered, 0);
}

TEST_F(Evaluation, PathsIncludeTheConnectionSegmentsAndNeverBeatTheStraightLine) {
  const RoadmapQuerier querier(s, g, kSerial);
  for (const Query& q : queries) {
    const auto len = querier.shortestPath(q);
    if (len) {
      EXPECT_GE(*len, SE3Space::distance(q.start, q.goal) - 1e-9);
    }
  }
}

// The lazily checked joining motions answer as checking every one first
// (connect() at both ends, then the search), on the full roadmap and on a
// sparse one whose far-apart vertices refuse many motions, whether a refusal
// leads to a new search or to checking every candidate.
TEST_F(Evaluation, LazyJoiningAnswersAsCheckingEveryMotion) {
  Roadmap sparse;
  for (VertexId v : g.vertexIds())
    if (v % 8 == 0) sparse.addVertex(g.state(v));
  const std::vector<VertexId> kept = sparse.vertexIds();
  for (std::size_t i = 1; i < kept.size(); ++i)
    if (s.world->isValid(sparse.state(kept[i]))) sparse.addEdge(kept[i - 1], kept[i]);  // a chain: long edges
  const auto more = drawQueries(s, 150, 7);
  int refused = 0;
  for (const Roadmap* r : {&g, &sparse}) {
    const RoadmapQuerier querier(s, *r, kSerial);
    for (const Query& q : more) {
      const auto from = querier.connect(q.start), to = querier.connect(q.goal);
      const auto eager = from.empty() || to.empty() ? std::nullopt : PathSearch(*r).length(from, to, q.goal);
      EXPECT_EQ(querier.shortestPath(q), eager);
      const auto path = querier.pathStates(q);
      ASSERT_EQ(path.has_value(), eager.has_value());
      if (path) {
        EXPECT_NEAR(pathLength(*path), *eager, 1e-9 * *eager);
      }
      refused += from.size() < prmStarK(r->vertexCount()) || to.size() < prmStarK(r->vertexCount());
    }
  }
  EXPECT_GT(refused, 50);  // the lazy search met refused motions
}

// More vertices to join (a larger query k) never lengthens a path nor loses a query.
TEST_F(Evaluation, ALargerQueryKOnlyShortensPaths) {
  const RoadmapQuerier rule(s, g, kSerial), wide(s, g, kSerial, CertificateMode::Auto, 3 * prmStarK(g.vertexCount()));
  int shorter = 0;
  for (const Query& q : queries) {
    const auto a = rule.shortestPath(q), b = wide.shortestPath(q);
    if (!a) continue;
    ASSERT_TRUE(b.has_value());
    EXPECT_LE(*b, *a * (1 + 1e-12));
    shorter += *b < *a * (1 - 1e-9);
  }
  EXPECT_GT(shorter, 0);
}

bool samePath(const std::optional<std::vector<State>>& a, const std::optional<std::vector<State>>& b) {
  if (!a || !b) return a.has_value() == b.has_value();
  return std::ranges::equal(*a, *b, [](const State& x, const State& y) {
    return x.t == y.t && x.q.coeffs() == y.q.coeffs();
  });
}

// As og::PRM, planning lets the goal join the start: ends in sight of each
// other get the straight motion, ends behind the wall the roadmap's path,
// and no query gets a longer path than the paper's protocol gives it.
TEST_F(Evaluation, PlanningJoinsTheGoalToTheStartAsOmplsPrm) {
  const RoadmapQuerier querier(s, g, kSerial);
  const Query in_sight{at(-3, 5), at(-3, 5.2)}, behind_wall{at(-0.9, 6), at(0.9, 6)};
  const auto direct = querier.planStates(in_sight);
  ASSERT_TRUE(direct.has_value());
  ASSERT_EQ(direct->size(), 2u);
  EXPECT_NEAR(pathLength(*direct), 0.2, 1e-12);
  EXPECT_GT(querier.pathStates(in_sight)->size(), 2u);
  EXPECT_TRUE(querier.pathStates(behind_wall).has_value());
  EXPECT_TRUE(samePath(querier.planStates(behind_wall), querier.pathStates(behind_wall)));
  int straight = 0;
  for (const Query& q : drawQueries(s, 150, 11)) {
    const auto planned = querier.planStates(q), paper = querier.pathStates(q);
    if (!paper) continue;
    ASSERT_TRUE(planned.has_value());
    EXPECT_LE(pathLength(*planned), pathLength(*paper) * (1 + 1e-12));
    if (planned->size() == 2) {
      ++straight;
      EXPECT_TRUE(LocalPlanner(s.space, *s.world).motionValid(q.start, q.goal));
    } else {
      EXPECT_TRUE(samePath(planned, paper));
    }
  }
  EXPECT_LT(straight, 150);  // most ends are too far apart to be each other's nearest
}

TEST_F(Evaluation, RemovingAnEdgeOnTheOnlyShortestPathRaisesDegradation) {
  // A straight chain along y = 0 and a detour chain along y = 3, joined at
  // both ends; the query runs along the straight one, just below it.
  const Scenario flat = test::flatWorld({});
  Roadmap ladder;
  for (double y : {0.0, 3.0})
    for (int x = -8; x <= 8; ++x) ladder.addVertex(at(x, y));
  for (VertexId i = 0; i < 16; ++i) ladder.addEdge(i, i + 1), ladder.addEdge(17 + i, 18 + i);
  ladder.addEdge(0, 17), ladder.addEdge(16, 33);
  Roadmap cut = ladder;
  cut.removeEdge(8, 9);
  const std::vector<Query> q{{at(-8, -0.5), at(8, -0.5)}};
  const auto before = evaluateRoadmap(flat, ladder, q, {}, kSerial);
  const auto after = evaluateRoadmap(flat, cut, q, {}, kSerial);
  ASSERT_TRUE(before.lengths[0] && after.lengths[0]);
  EXPECT_GT(compare(before, after).path_degradation, 1.05);
}

TEST_F(Evaluation, ADisconnectedRoadmapAnswersFewerQueries) {
  Roadmap half;
  for (VertexId v : g.vertexIds())
    if (g.state(v).t.x() < 0) half.addVertex(g.state(v));  // only one side of the wall
  const auto full = evaluateRoadmap(s, g, queries, samples, kSerial);
  const auto e = evaluateRoadmap(s, half, queries, samples, kSerial);
  EXPECT_LT(e.answered_share, full.answered_share);
  EXPECT_LT(e.connectivity, full.connectivity);
}

TEST_F(Evaluation, QueriesAreSeededAndValid) {
  const auto again = drawQueries(s, 40, 1);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    EXPECT_EQ(queries[i].start.t, again[i].start.t);
    EXPECT_TRUE(s.world->isValid(queries[i].goal));
  }
  EXPECT_NE(drawQueries(s, 1, 2)[0].start.t, queries[0].start.t);
}

}  // namespace
}  // namespace rsec

namespace rsec {
namespace {

// The three query protocols: every one is 1 against itself; graph lengths
// are the joined paths less their joins; a vertex pair is answered from the
// vertices its originals were contracted into.
TEST_F(Evaluation, EachProtocolCountsAsItSays) {
  const VertexPairs pairs = drawVertexPairs(g.originalCount(), 40, 3);
  ASSERT_EQ(pairs.pairs.size(), 40u);
  EXPECT_EQ(drawVertexPairs(g.originalCount(), 40, 3).pairs, pairs.pairs);  // seeded
  const auto e = evaluateRoadmap(s, g, queries, samples, kSerial, CertificateMode::Auto, {}, 0, pairs);
  for (const QueryProtocol p : {QueryProtocol::Joined, QueryProtocol::Graph, QueryProtocol::Vertices}) {
    const Comparison c = compare(e, e, p);
    EXPECT_DOUBLE_EQ(c.path_degradation, 1.0) << toString(p);
    EXPECT_GT(c.common_answered, 30u) << toString(p);
  }
  for (std::size_t i = 0; i < queries.size(); ++i) {
    ASSERT_EQ(e.lengths[i].has_value(), e.graph_lengths[i].has_value());
    if (e.lengths[i]) {
      EXPECT_LT(*e.graph_lengths[i], *e.lengths[i]);  // the joins are left out
      EXPECT_GE(*e.graph_lengths[i], 0.0);
    }
  }
  PathSearch search(g);
  for (std::size_t i = 0; i < pairs.pairs.size(); ++i) {
    const auto [a, b] = pairs.pairs[i];
    const PathEnd from{a, 0.0}, to{b, 0.0};
    EXPECT_EQ(e.pair_lengths[i], search.length({&from, 1}, {&to, 1}, g.state(b)));  // an original is its own originals
  }
  EXPECT_EQ(parseQueryProtocol("vertices"), QueryProtocol::Vertices);
  EXPECT_THROW(parseQueryProtocol("random"), SettingsError);
}

TEST_F(Evaluation, ContractedVerticesAnswerTheirOriginalsPairs) {
  Roadmap sparse = g;
  // Contract the first edge of vertex 0: its two ends become one vertex at the first's state.
  ASSERT_FALSE(sparse.neighbors(0).empty());
  const VertexId other = sparse.neighbors(0).front().id;
  const VertexPairs pairs{g.originalCount(), {{0, other}, {0, other == 5 ? 6u : 5u}}};
  const VertexId p = sparse.contract(0, other, g.state(0));
  const auto e = evaluateRoadmap(s, sparse, queries, samples, kSerial, CertificateMode::Auto, {}, 0, pairs);
  EXPECT_EQ(e.pair_lengths[0], 0.0);  // both were contracted into p
  PathSearch search(sparse);
  const PathEnd from{p, 0.0}, to{5, 0.0};
  EXPECT_EQ(e.pair_lengths[1], search.length({&from, 1}, {&to, 1}, sparse.state(5)));
  // A roadmap of other originals (SPARS2 makes its own) answers no pair.
  const auto none = evaluateRoadmap(s, sparse, queries, samples, kSerial, CertificateMode::Auto, {}, 0,
                                    VertexPairs{g.originalCount() + 1, pairs.pairs});
  EXPECT_FALSE(none.pair_lengths[0] || none.pair_lengths[1]);
}

}  // namespace
}  // namespace rsec
