// Roadmap checks: the defects a scenario's geometry finds, the roadmap
// without them, components, and what checkRoadmap reports.
#include "rsec/core/graph/roadmap_check.h"

#include <gtest/gtest.h>

#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;
using test::at;

// A wall across x = 0 from y = -5 to 5.
Scenario wallWorld() { return test::flatWorld({{{-0.1, -5, -1}, {0.1, 5, 1}}}); }

// 0 and 1 beside the wall, 2 in it, 3 out of bounds, 4 and 5 apart from the rest.
Roadmap withDefects() {
  Roadmap g;
  for (const State& s : {at(-3, 0), at(3, 0), at(0, 0), at(12, 0), at(-3, 8), at(3, 8)}) g.addVertex(s);
  g.addEdge(0, 1);  // through the wall
  g.addEdge(0, 2);
  g.addEdge(1, 3);
  g.addEdge(4, 5);
  g.setOriginals({at(-3, 0), at(3, 0), at(0, 0), at(12, 0), at(-3, 8), at(3, 8)});
  return g;
}

TEST(RoadmapCheck, FindsVerticesOutOfBoundsInCollisionAndBlockedEdges) {
  const Scenario s = wallWorld();
  const RoadmapDefects d = findDefects(s, withDefects(), kSerial);
  EXPECT_EQ(d.out_of_bounds, std::vector<VertexId>{3});
  EXPECT_EQ(d.in_collision, std::vector<VertexId>{2});
  EXPECT_EQ(d.blocked_edges, (std::vector<std::pair<VertexId, VertexId>>{{0, 1}}));
  EXPECT_FALSE(checkRoadmap(s, withDefects(), kSerial).empty());
}

TEST(RoadmapCheck, WithoutDefectsKeepsWhatIsValidRenumbered) {
  const Scenario s = wallWorld();
  const Roadmap g = withDefects();
  const Roadmap clean = withoutDefects(g, findDefects(s, g, kSerial));
  EXPECT_EQ(clean.vertexCount(), 4u);
  EXPECT_EQ(clean.edgeCount(), 1u);  // 4 - 5, now 2 - 3
  EXPECT_TRUE(clean.hasEdge(2, 3));
  EXPECT_TRUE(findDefects(s, clean, kSerial).empty());
  EXPECT_EQ(checkRoadmap(s, clean, kSerial), std::vector<std::string>{});
  EXPECT_EQ(componentCount(clean), 3u);
  const Roadmap largest = largestComponent(clean);
  EXPECT_EQ(largest.vertexCount(), 2u);
  EXPECT_EQ(largest.edgeCount(), 1u);
}

TEST(RoadmapCheck, ADriftBeyondTheBoundIsReported) {
  const Scenario s = wallWorld();
  Roadmap g;
  g.addVertex(at(-3, 6));
  g.addVertex(at(-1, 6));
  g.addEdge(0, 1);
  g.setOriginals({at(-3, 6), at(-1, 6)});
  const VertexId p = g.contract(0, 1, at(-2, 6));
  ASSERT_EQ(g.vertexCount(), 1u);
  EXPECT_TRUE(checkRoadmap(s, g, kSerial, {true, 1.5}).empty());
  const auto problems = checkRoadmap(s, g, kSerial, {true, 0.5});
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find(std::to_string(p)), std::string::npos) << problems.front();
}

TEST(RoadmapCheck, FindsWrongWeightsAndBlockedEdges) {
  const Scenario s = test::flatWorld({{{1.4, -1, -1}, {1.6, 1, 1}}});
  Roadmap g;
  g.addVertex(at(0, 0));
  g.addVertex(at(3, 0));
  g.addVertex(at(0, 3));
  g.addEdge(0, 1);          // through the obstacle
  g.addEdge(0, 2, 7.0);     // wrong weight
  const auto problems = checkRoadmap(s, g, kSerial);
  ASSERT_EQ(problems.size(), 3u) << ::testing::PrintToString(problems);  // the weight, seen from both ends, and the blocked motion
  EXPECT_NE(problems[0].find("weight"), std::string::npos);
  EXPECT_NE(problems[2].find("collision"), std::string::npos);
}

TEST(RoadmapCheck, CountsComponents) {
  Roadmap g;
  for (double x : {0.0, 1.0, 2.0}) g.addVertex(at(x, 0));
  g.addEdge(0, 1);
  EXPECT_EQ(componentCount(g), 2u);
  g.addVertex(at(5, 5));
  EXPECT_EQ(componentCount(g), 3u);
  g.addEdge(1, 2);
  EXPECT_EQ(componentCount(g), 2u);
}

}  // namespace
}  // namespace rsec
