// Roadmaps as OMPL builds them, against OMPL's own planner on a box world:
// rsec's `--connect ompl` is OMPL PRMstar's growth (its edge count and
// degree histogram); the OMPL generator's growth is OMPL's, roadmap for
// roadmap, and with expansion it is fixed by the seed. Its comparison with
// OMPL's timed solve() is on a built-in mesh (tests/apps/ompl_generator_test).
#include "rsec/core/ompl/ompl_prm_star.h"

#include <gtest/gtest.h>

#include <array>
#include <set>

#include "ompl_planners.h"
#include "roadmaps.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/prm/prm_star.h"
#include "worlds.h"

namespace rsec {
namespace {

// The cubicles of tests/support: a wall with a window and a pillar.
Scenario world() {
  return test::boxWorld(Bounds{{-10, -10, -10}, {10, 10, 10}},
                        {{{-0.5, -10, -10}, {0.5, -2, 10}}, {{-0.5, 2, -10}, {0.5, 10, 10}}, {{4, -1, -10}, {6, 1, 10}}},
                        0.3);
}

constexpr unsigned kVertices = 1500;

Roadmap omplsOwn(const Scenario& s, bool solve) {
  return test::omplsPrmStar(s, test::at(-8, 0), test::at(8, 0), kVertices, 3, solve);
}

TEST(OmplPrmStar, ConnectOmplIsOmplsGrowth) {
  const Scenario s = world();
  PrmSettings prm;
  prm.vertices = kVertices;
  prm.connect = PrmConnect::Ompl;
  const SerialExecutor serial;
  const Roadmap ours = PrmStar(s, prm, serial).build(), theirs = omplsOwn(s, false);
  EXPECT_NEAR(static_cast<double>(ours.edgeCount()) / static_cast<double>(theirs.edgeCount()), 1.0, 0.03);
  EXPECT_LT(test::degreeHistogramDistance(ours, theirs), 0.1);
}

// Each edge as the pair of its ends' coordinates.
std::set<std::pair<std::array<double, 7>, std::array<double, 7>>> motions(const Roadmap& g) {
  const auto key = [&](VertexId v) {
    const State& s = g.state(v);
    return std::array<double, 7>{s.t.x(), s.t.y(), s.t.z(), s.q.w(), s.q.x(), s.q.y(), s.q.z()};
  };
  std::set<std::pair<std::array<double, 7>, std::array<double, 7>>> out;
  g.forEachEdge([&](VertexId u, VertexId v, double) { out.insert(std::minmax(key(u), key(v))); });
  return out;
}

TEST(OmplPrmStar, ItsGrowthIsOmplsOwnPlannersForTheSeed) {
  const Scenario s = world();
  OmplPrmStarSettings settings;
  settings.vertices = kVertices;
  settings.seed = 3;  // omplsOwn's
  settings.expand = false;
  const Roadmap ours = omplPrmStarRoadmap(s, settings), theirs = omplsOwn(s, false);
  EXPECT_EQ(ours.edgeCount(), theirs.edgeCount());
  EXPECT_EQ(motions(ours), motions(theirs));  // OMPL's PlannerData leaves out (and renumbers around) lone milestones
}

TEST(OmplPrmStar, ASeedFixesTheRoadmapAndExpansionHalvesTheEdges) {
  const Scenario s = world();
  OmplPrmStarSettings settings;
  settings.vertices = kVertices;
  OmplPrmStarStats stats;
  const Roadmap a = omplPrmStarRoadmap(s, settings, &stats);
  EXPECT_GE(a.vertexCount(), kVertices);
  EXPECT_LT(a.vertexCount(), kVertices + 10);  // an expansion's last chain may overshoot
  EXPECT_GT(stats.expanded_vertices, kVertices / 10);
  test::expectIdentical(a, omplPrmStarRoadmap(s, settings));
  settings.seed = 2;
  EXPECT_NE(test::structureDigest(a), test::structureDigest(omplPrmStarRoadmap(s, settings)));
  settings.expand = false;
  EXPECT_GT(omplPrmStarRoadmap(s, settings).edgeCount(), a.edgeCount() * 3 / 2);
}

}  // namespace
}  // namespace rsec
