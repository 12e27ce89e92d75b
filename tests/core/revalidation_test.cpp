// Revalidation: a roadmap in another scene keeps what the scene allows,
// counts what it lost, and the repair brings back the originals it allows.
#include <gtest/gtest.h>

#include "roadmaps.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/revalidation/revalidation.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;
const SerialExecutor kSerial;

// A vertex at each of four points on a line, joined in a path. The changed
// scenes' obstacles are thinner than the robot, which they cross (mesh
// collision detects crossing surfaces, not containment).
Roadmap line() {
  Roadmap g;
  for (double x : {-6.0, -2.0, 2.0, 6.0}) g.addVertex(at(x, 0));
  for (VertexId v = 0; v + 1 < 4; ++v) g.addEdge(v, v + 1);
  return g;
}

TEST(Revalidation, InItsOwnSceneTheRoadmapIsUnchanged) {
  const Scenario s = test::flatWorld({});
  const Roadmap g = line();
  const auto r = revalidate(s, g, kSerial);
  test::expectIdentical(r.roadmap, g.compacted());
  EXPECT_EQ(r.figures.lost_vertices + r.figures.lost_edges + r.figures.lost_originals, 0u);
  EXPECT_EQ(r.figures.components_before, 1u);
  EXPECT_EQ(r.figures.components_after, 1u);
}

TEST(Revalidation, AnObstacleTakesTheEdgeItCrossesAndTheVertexInIt) {
  const Scenario pillar = test::flatWorld({{{-0.1, -1, -1}, {0.1, 1, 1}}, {{5.9, -1, -1}, {6.1, 1, 1}}});
  const auto r = revalidate(pillar, line(), kSerial);
  const auto& f = r.figures;
  EXPECT_EQ(f.lost_vertices, 1u);  // at x = 6, in the second wall
  EXPECT_EQ(f.blocked_edges, 1u);  // (-2, 2) crosses the pillar
  EXPECT_EQ(f.lost_edges, 2u);     // that one and (2, 6)
  EXPECT_EQ(f.lost_originals, 1u);
  EXPECT_EQ(r.roadmap.vertexCount(), 3u);
  EXPECT_EQ(r.roadmap.edgeCount(), 1u);
  EXPECT_EQ(f.components_after, 2u);
  EXPECT_DOUBLE_EQ(f.largest_component_after, 2.0 / 3);
  EXPECT_TRUE(checkRoadmap(pillar, r.roadmap, kSerial).empty());  // a roadmap of its own, originals renumbered
  EXPECT_GT(f.checks.collision, 0u);
}

// A contracted vertex in the obstacle: the repair brings back its originals
// outside it, joined to its kept neighbours and to each other.
TEST(Revalidation, TheRepairBringsBackTheOriginalsTheSceneAllows) {
  Roadmap g;
  for (double x : {-6.0, -1.0, 1.0, 6.0}) g.addVertex(at(x, 0));
  g.addEdge(0, 1), g.addEdge(1, 2), g.addEdge(2, 3);
  g.contract(1, 2, at(0, 0));  // stands in the wall; its originals at x = -1 and 1 do not
  const Scenario box = test::flatWorld({{{-0.1, -1, -1}, {0.1, 1, 1}}});
  const auto plain = revalidate(box, g, kSerial);
  EXPECT_EQ(plain.figures.lost_vertices, 1u);
  EXPECT_EQ(plain.figures.lost_originals, 2u);
  EXPECT_EQ(plain.roadmap.edgeCount(), 0u);

  const auto repaired = revalidate(box, g, kSerial, {.repair = true});
  const auto& f = repaired.figures;
  EXPECT_EQ(f.restored_vertices, 2u);
  EXPECT_EQ(f.restored_edges, 2u);  // each to its side's kept neighbour; the two are split by the wall
  EXPECT_EQ(f.lost_originals, 0u);
  EXPECT_EQ(repaired.roadmap.vertexCount(), 4u);
  EXPECT_EQ(repaired.roadmap.originalCount(), 4u);
  EXPECT_TRUE(checkRoadmap(box, repaired.roadmap, kSerial, {.geometry = true, .drift_bound = 0.0}).empty());
}

TEST(Revalidation, CertificatesFindTheSameDefects) {
  const Scenario s = test::boxWorld(Bounds{{-10, -10, -10}, {10, 10, 10}}, {{{-0.5, -10, -10}, {0.5, -2, 10}}});
  PrmSettings st;
  st.vertices = 300;
  const Roadmap g = PrmStar(test::boxWorld(s.space.bounds(), {}), st, kSerial).build();
  const auto plain = revalidate(s, g, kSerial);
  CertificatePolicy on;
  on.enabled = true;
  const auto certified = revalidate(s, g, kSerial, {.certificates = on});
  test::expectIdentical(plain.roadmap, certified.roadmap);
  EXPECT_GT(plain.figures.lost_edges, 0u);
  EXPECT_LT(certified.figures.checks.collision, plain.figures.checks.collision);
}

}  // namespace
}  // namespace rsec
