// The edge orders and contraction points as policy tables: each key as the
// paper's heuristic defines it, and the names each table parses and lists.
#include <gtest/gtest.h>

#include "rsec/core/contraction/edge_order.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/base/settings_error.h"

namespace rsec {
namespace {

// Vertices 0 and 1 share neighbours 2 and 3; 1 has 4 besides.
Roadmap graph() {
  Roadmap g{SE3Metric()};
  for (int i = 0; i < 5; ++i) g.addVertex(State{Eigen::Vector3d(i, 0, 0), Eigen::Quaterniond::Identity()});
  for (const auto& [u, v] : std::vector<std::pair<VertexId, VertexId>>{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {1, 4}})
    g.addEdge(u, v);
  return g;
}

TEST(EdgeOrder, EachKeyIsItsHeuristic) {
  const Roadmap g = graph();
  const std::vector<double> clearance{3.0, 1.0, 2.0, 2.0, 2.0};
  const auto key = [&](EdgeOrder o, std::uint64_t ticket = 0) { return policyOf(o).key({g, 0, 1, ticket, clearance, 0.5}); };
  EXPECT_DOUBLE_EQ(key(EdgeOrder::DegSum), 3 + 4);                    // low degree sum first
  EXPECT_DOUBLE_EQ(key(EdgeOrder::Fifo, 17), 17);                     // first queued first
  EXPECT_DOUBLE_EQ(key(EdgeOrder::Compressibility), -2.0 / (7 - 2));  // |N∩N| / |N∪N|, high first
  EXPECT_DOUBLE_EQ(key(EdgeOrder::Clearance), -1.0);                  // the smaller end's, high first
  EXPECT_DOUBLE_EQ(key(EdgeOrder::MotionClearance), -0.5);            // the least along the motion, high first
  EXPECT_EQ(policyOf(EdgeOrder::Clearance).clearances, Clearances::Vertices);
  EXPECT_EQ(policyOf(EdgeOrder::MotionClearance).clearances, Clearances::Motions);
  EXPECT_FALSE(policyOf(EdgeOrder::DegSum).needsClearances());
  EXPECT_EQ(policyOf(EdgeOrder::DegSum).rekey, Rekey::CommonNeighbours);
}

TEST(EdgeOrder, NamesParseBackAndUnknownOnesAreRefused) {
  for (const auto& name : edgeOrderNames()) EXPECT_EQ(toString(parseEdgeOrder(name)), name);
  for (const auto& name : contractionPointNames()) EXPECT_EQ(toString(parseContractionPoint(name)), name);
  EXPECT_THROW(parseEdgeOrder("best"), SettingsError);
  EXPECT_THROW(parseContractionPoint("centre"), SettingsError);
  EXPECT_NE(edgeOrderChoices().find("deg_sum (low degree sum first)"), std::string::npos);
}

TEST(ContractionPoint, RangesSayWhereAPointMayLie) {
  const auto& midpoint = policyOf(ContractionPoint::Midpoint);
  ASSERT_EQ(midpoint.fractions().size(), 1u);
  EXPECT_DOUBLE_EQ(midpoint.fractions()[0][0], 0.5);
  const auto& endpoint = policyOf(ContractionPoint::Endpoint);
  EXPECT_TRUE(endpoint.endpoint);
  EXPECT_EQ(endpoint.fractions().size(), 2u);
  EXPECT_TRUE(policyOf(ContractionPoint::Random).random);
}

}  // namespace
}  // namespace rsec
