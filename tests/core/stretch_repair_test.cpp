// The global stretch repair: after it, every two vertices the contraction
// left are within the bound of their distance through the original roadmap
// (each joined to it as a query is), computed here by A* independently; the
// result is a valid roadmap with the drift bound intact (the same at any
// thread count: tests/parallel/determinism_test).
#include <gtest/gtest.h>

#include <cmath>

#include "roadmaps.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/graph/path_search.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/contraction/stretch_repair.h"
#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;

Scenario world() {
  return test::boxWorld(Bounds{{-10, -10, -10}, {10, 10, 10}},
                        {{{-0.5, -10, -10}, {0.5, -2, 10}}, {{-0.5, 2, -10}, {0.5, 10, 10}}, {{4, -1, -10}, {6, 1, 10}}},
                        0.3);
}

double through(const Roadmap& g, std::span<const PathEnd> from, std::span<const PathEnd> to, const State& goal) {
  PathSearch search(g);
  return search.length(from, to, goal).value_or(std::numeric_limits<double>::infinity());
}

// A 600-vertex roadmap of the world and its RSEC contraction at d = 0.2.
class StretchRepair : public ::testing::Test {
 protected:
  static RsecSettings settings() {
    RsecSettings st;
    st.drift = 0.2;
    return st;
  }
  const Scenario s = world();
  const Roadmap original = [this] {
    PrmSettings prm;
    prm.vertices = 600;
    return PrmStar(s, prm, kSerial).build();
  }();
  const RsecSettings st = settings();
  const Roadmap contracted = Rsec(s, st, kSerial).run(original);
};

TEST_F(StretchRepair, EveryPairOfTheContractedVerticesMeetsTheBound) {
  constexpr double t = 1.1;
  StretchRepairStats stats;
  const Roadmap repaired = repairStretch(s, original, contracted, kSerial, {t}, &stats);
  ASSERT_GT(stats.violations, 0u) << "the test needs pairs to repair";
  EXPECT_EQ(stats.unrepaired, 0u);
  EXPECT_EQ(repaired.vertexCount(), contracted.vertexCount() + stats.restored_vertices);
  RoadmapCheckOptions check;
  check.drift_bound = st.drift * s.diagonal();
  EXPECT_EQ(checkRoadmap(s, repaired, kSerial, check), std::vector<std::string>{});

  const RoadmapQuerier querier(s, original, kSerial);
  const auto kept = contracted.vertexIds();
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = i + 1; j < kept.size(); ++j) {
      const VertexId a = kept[i], b = kept[j];
      const auto ca = querier.connect(repaired.state(a)), cb = querier.connect(repaired.state(b));
      if (ca.empty() || cb.empty()) continue;
      const double reference = through(original, ca, cb, repaired.state(b));
      const PathEnd from[] = {{a, 0}}, to[] = {{b, 0}};
      EXPECT_LE(through(repaired, from, to, repaired.state(b)), t * reference * (1 + 1e-9)) << a << " " << b;
    }
}

// Training queries: each one the original answers is within the bound on
// the repaired roadmap (checked by a querier of its own), unless counted
// unrepaired; the evaluation's queries, drawn from the same seed, are others.
TEST_F(StretchRepair, TrainingQueriesAreHeldToTheBound) {
  StretchRepairSettings repair{.stretch = 1.2, .training_queries = 80, .seed = 3};
  StretchRepairStats stats;
  const Roadmap repaired = repairStretch(s, original, contracted, kSerial, repair, &stats);
  ASSERT_GT(stats.query_violations, 0u) << "the test needs queries to repair";
  EXPECT_GT(stats.queries_repaired, 0u);
  RoadmapCheckOptions check;
  check.drift_bound = st.drift * s.diagonal();
  EXPECT_EQ(checkRoadmap(s, repaired, kSerial, check), std::vector<std::string>{});
  const RoadmapQuerier before(s, original, kSerial), after(s, repaired, kSerial);
  std::size_t beyond = 0;
  for (const Query& q : drawTrainingQueries(s, 80, 3)) {
    const auto reference = before.shortestPath(q);
    if (!reference) continue;
    const auto length = after.shortestPath(q);
    beyond += !length || *length > 1.2 * *reference * (1 + 1e-12);
  }
  EXPECT_EQ(beyond, stats.queries_unrepaired);
  EXPECT_LT(beyond, stats.query_violations);
  const auto training = drawTrainingQueries(s, 5, 3), evaluation = drawQueries(s, 5, 3);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_FALSE(training[i].start.t == evaluation[i].start.t) << i;
}

TEST(StretchRepairSettings, RefusesABoundBelowOne) {
  EXPECT_THROW(StretchRepairSettings{0.9}.validate(), SettingsError);
  EXPECT_THROW(StretchRepairSettings{std::nan("")}.validate(), SettingsError);
}

}  // namespace
}  // namespace rsec
