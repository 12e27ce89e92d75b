// The greedy t-spanner: every edge of the input keeps a path within t times
// its weight, and a larger t keeps fewer edges.
#include "rsec/core/spanner/greedy_spanner.h"

#include <gtest/gtest.h>

#include "rsec/core/graph/path_search.h"
#include "rsec/core/base/random.h"
#include "rsec/core/base/settings_error.h"
#include "worlds.h"

namespace rsec {
namespace {

// A random geometric graph in the plane: 60 vertices, each joined to the
// others within 3 (weights are the SE(3) distances).
Roadmap randomGraph(std::uint64_t seed) {
  Rng rng(seed);
  Roadmap g;
  for (int i = 0; i < 60; ++i) g.addVertex(test::at(10 * uniform01(rng), 10 * uniform01(rng)));
  for (VertexId u = 0; u < 60; ++u)
    for (VertexId v = u + 1; v < 60; ++v)
      if (SE3Space::distance(g.state(u), g.state(v)) < 3) g.addEdge(u, v);
  return g;
}

TEST(GreedySpanner, StretchBoundHoldsAndSizeShrinksWithT) {
  const Roadmap g = randomGraph(6);
  std::size_t previous = g.edgeCount() + 1;
  for (double t : {1.0, 1.5, 2.0, 4.0}) {
    SCOPED_TRACE(t);
    const Roadmap h = greedySpanner(g, {t});
    EXPECT_EQ(h.vertexCount(), g.vertexCount());
    PathSearch search(h);
    g.forEachEdge([&](VertexId u, VertexId v, double w) {
      const PathEnd from{u, 0.0}, to{v, 0.0};
      EXPECT_TRUE(search.length({&from, 1}, {&to, 1}, h.state(v), t * w + 1e-9)) << u << "-" << v;
    });
    EXPECT_LE(h.edgeCount(), previous);
    previous = h.edgeCount();
  }
  EXPECT_LT(previous, g.edgeCount() / 2);
}

TEST(GreedySpanner, RefusesAStretchBelowOne) { EXPECT_THROW(greedySpanner(Roadmap{}, {0.5}), SettingsError); }

}  // namespace
}  // namespace rsec
