// Serial PRM* on a small world: the reference the parallel builder must match.
#include <gtest/gtest.h>

#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/planners/prm/ConnectionStrategy.h>

#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/base/settings_error.h"
#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;

TEST(PrmStar, DefaultKIsOmplsPrmStarK) {
  EXPECT_EQ(prmStarK(5000), 28u);   // ceil(e * 7/6 * ln 5000) = ceil(27.01)
  EXPECT_EQ(prmStarK(20000), 32u);
}

TEST(PrmStar, BuildsAValidRoadmapWithoutDuplicates) {
  const Scenario s = test::flatWorld({{{-0.5, -10, -1}, {0.5, 6, 1}}});
  PrmSettings settings;
  settings.vertices = 300;
  PrmStar prm(s, settings, kSerial);
  const Roadmap g = prm.build();
  EXPECT_EQ(g.vertexCount(), 300u);
  EXPECT_GT(g.edgeCount(), 300u * settings.effectiveK() / 4);
  EXPECT_LE(g.edgeCount(), prm.stats().candidate_edges);
  EXPECT_LT(g.edgeCount(), prm.stats().candidate_edges);  // the wall blocks some
  EXPECT_TRUE(checkRoadmap(s, g, kSerial).empty());
}

TEST(PrmStar, EveryVertexHasItsKNearestAsCandidates) {
  const Scenario s = test::flatWorld({});
  PrmSettings settings;
  settings.vertices = 100;
  settings.k = 5;
  const PrmStar prm(s, settings, kSerial);
  const auto states = prm.sample();
  const auto nn = prm.nearest(states);
  for (std::size_t i = 0; i < nn.size(); ++i) {
    ASSERT_EQ(nn[i].size(), 5u);
    double kth = 0;
    for (VertexId j : nn[i]) kth = std::max(kth, SE3Space::distance(states[i], states[j]));
    for (std::size_t j = 0; j < states.size(); ++j) {
      if (j != i && std::find(nn[i].begin(), nn[i].end(), j) == nn[i].end()) {
        EXPECT_GE(SE3Space::distance(states[i], states[j]), kth);
      }
    }
  }
}

// --connect ompl: the candidate pairs are the ones OMPL's own KStarStrategy
// picks when PRM::addMilestone adds the states in order (the new milestone
// counts in n, and is not yet among the neighbours searched).
TEST(PrmStar, OmplConnectionIsKStarStrategysEdgeSet) {
  const Scenario s = test::flatWorld({});
  PrmSettings settings;
  settings.vertices = 400;
  settings.connect = PrmConnect::Ompl;
  const PrmStar prm(s, settings, kSerial);
  const auto states = prm.sample();
  const auto ours = PrmStar::candidateEdges(prm.nearest(states));

  auto nn = std::make_shared<ompl::NearestNeighborsLinear<VertexId>>();
  nn->setDistanceFunction([&](VertexId a, VertexId b) { return SE3Space::distance(states[a], states[b]); });
  std::size_t milestones = 0;
  ompl::geometric::KStarStrategy<VertexId> strategy([&] { return static_cast<unsigned>(milestones); }, nn,
                                                    SE3Space::kDof);
  std::vector<std::pair<VertexId, VertexId>> omplEdges;
  for (VertexId i = 0; i < states.size(); ++i) {
    ++milestones;
    for (VertexId j : strategy(i)) omplEdges.emplace_back(std::min(i, j), std::max(i, j));
    nn->add(i);
  }
  std::sort(omplEdges.begin(), omplEdges.end());
  EXPECT_EQ(ours, omplEdges);
  EXPECT_GT(ours.size(), 400u * 10);
}

TEST(PrmStar, OmplConnectionRefusesAGivenK) {
  PrmSettings settings;
  settings.connect = PrmConnect::Ompl;
  settings.k = 10;
  EXPECT_THROW(settings.validate(), SettingsError);
}

TEST(PrmStar, SameSeedSameRoadmapOtherSeedOther) {
  const Scenario s = test::flatWorld({});
  PrmSettings settings;
  settings.vertices = 50;
  const auto build = [&](std::uint64_t seed) {
    settings.seed = seed;
    return PrmStar(s, settings, kSerial).build();
  };
  const Roadmap a = build(1), b = build(1), c = build(2);
  EXPECT_EQ(a.state(7).t, b.state(7).t);
  EXPECT_NE(a.state(7).t, c.state(7).t);
}

TEST(PrmSettings, RejectsNonsense) {
  PrmSettings s;
  s.vertices = 1;
  EXPECT_THROW(s.validate(), SettingsError);
  s = {};
  s.k = 0;
  EXPECT_THROW(s.validate(), SettingsError);
  s = {};
  s.radius = -1;
  EXPECT_THROW(s.validate(), SettingsError);
  EXPECT_THROW(PrmSettings::preset("huge"), SettingsError);
}

}  // namespace
}  // namespace rsec
