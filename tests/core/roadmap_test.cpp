// The roadmap graph and its contraction primitive.
#include <gtest/gtest.h>

#include "rsec/core/graph/roadmap.h"
#include "rsec/core/graph/roadmap_check.h"
#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;

using test::at;

// u=0, v=1, w=2 (common neighbour), x=3 (only u's), y=4 (only v's).
Roadmap triangleWithTails() {
  Roadmap g;
  for (double x : {0.0, 1.0, 0.5, -1.0, 2.0}) g.addVertex(at(x, x == 0.5 ? 1.0 : 0.0));
  for (auto [a, b] : {std::pair{0, 1}, {0, 2}, {1, 2}, {0, 3}, {1, 4}}) g.addEdge(a, b);
  return g;
}

TEST(Roadmap, AddEdgeRejectsSelfLoopsAndDuplicates) {
  Roadmap g = triangleWithTails();
  EXPECT_FALSE(g.addEdge(0, 0));
  EXPECT_FALSE(g.addEdge(1, 0));
  EXPECT_EQ(g.edgeCount(), 5u);
  EXPECT_DOUBLE_EQ(g.neighbors(0)[0].weight, 1.0);
}

TEST(Roadmap, UnionAndIntersectionOfNeighbourSets) {
  const Roadmap g = triangleWithTails();
  EXPECT_EQ(g.neighborUnion(0, 1), (std::vector<VertexId>{2, 3, 4}));
  EXPECT_EQ(g.commonNeighborCount(0, 1), 1u);
}

TEST(Roadmap, ContractionOfATriangleMergesTheCommonNeighboursEdges) {
  Roadmap g = triangleWithTails();
  const VertexId p = g.contract(0, 1, at(0.5, 0));
  EXPECT_FALSE(g.alive(0));
  EXPECT_FALSE(g.alive(1));
  EXPECT_EQ(g.vertexCount(), 4u);
  // (0,1) removed; (0,2) and (1,2) merged into (p,2); (0,3), (1,4) became (p,3), (p,4).
  EXPECT_EQ(g.edgeCount(), 3u);
  EXPECT_TRUE(g.hasEdge(p, 2) && g.hasEdge(p, 3) && g.hasEdge(p, 4));
  EXPECT_EQ(g.degree(2), 1u);
  EXPECT_DOUBLE_EQ(g.neighbors(2)[0].weight, 1.0);  // recomputed from p
  EXPECT_EQ(std::vector<VertexId>(g.ancestors(p).begin(), g.ancestors(p).end()), (std::vector<VertexId>{0, 1}));
}

// The larger ancestor list is kept and the smaller appended (no copy of the
// larger, no sort); compaction sorts them, as files store them.
TEST(Roadmap, ContractionAppendsTheSmallerAncestorListAndCompactionSortsIt) {
  Roadmap g = triangleWithTails();
  const VertexId p = g.contract(1, 2, at(0.75, 0.5));
  const VertexId q = g.contract(0, p, at(0.5, 0.25));
  using Ids = std::vector<VertexId>;
  EXPECT_EQ(Ids(g.ancestors(q).begin(), g.ancestors(q).end()), (Ids{1, 2, 0}));
  const Roadmap c = g.compacted();
  EXPECT_EQ(Ids(c.ancestors(2).begin(), c.ancestors(2).end()), (Ids{0, 1, 2}));  // q, last
}

TEST(Roadmap, CompactionRenumbersDenselyAndKeepsProvenance) {
  Roadmap g = triangleWithTails();
  g.contract(0, 1, at(0.5, 0));
  const Roadmap c = g.compacted();
  EXPECT_EQ(c.idBound(), 4u);
  EXPECT_EQ(c.edgeCount(), 3u);
  EXPECT_EQ(c.originalCount(), 5u);
  EXPECT_EQ(c.ancestors(3).size(), 2u);  // the contracted vertex, last
  const Scenario s = test::flatWorld({});
  EXPECT_TRUE(checkRoadmap(s, c, kSerial).empty());
}

}  // namespace
}  // namespace rsec
