// SPANNER baselines: the stretch bound holds for every pair on random
// weighted graphs small enough for all-pairs shortest paths.
#include <gtest/gtest.h>

#include <limits>

#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/spanner/spanner.h"
#include "worlds.h"

namespace rsec {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A random geometric-ish graph: 80 vertices in a cube, each joined to 12 near ones.
Roadmap randomGraph(std::uint64_t seed) {
  Rng rng(seed);
  Roadmap g;
  const SE3Space space(Bounds{{0, 0, 0}, {10, 10, 10}});
  for (int i = 0; i < 80; ++i) g.addVertex(space.sampleUniform(rng));
  for (VertexId u = 0; u < 80; ++u)
    for (int j = 0; j < 12; ++j) g.addEdge(u, static_cast<VertexId>(rng() % 80));
  return g;
}

std::vector<std::vector<double>> allPairs(const Roadmap& g) {
  const std::size_t n = g.idBound();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, kInf));
  for (VertexId u = 0; u < n; ++u) {
    d[u][u] = 0;
    for (const auto& e : g.neighbors(u)) d[u][e.id] = std::min(d[u][e.id], e.weight);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

void expectStretch(const Roadmap& g, const Roadmap& h, double t) {
  ASSERT_EQ(h.vertexCount(), g.vertexCount());
  const auto dg = allPairs(g), dh = allPairs(h);
  for (std::size_t i = 0; i < dg.size(); ++i)
    for (std::size_t j = 0; j < dg.size(); ++j) {
      if (dg[i][j] == kInf) {
        EXPECT_EQ(dh[i][j], kInf);
        continue;
      }
      ASSERT_LE(dh[i][j], t * dg[i][j] * (1 + 1e-12)) << i << " " << j;
    }
  h.forEachEdge([&](VertexId u, VertexId v, double) { EXPECT_TRUE(g.hasEdge(u, v)); });  // edges only removed
}

TEST(BaswanaSen, StretchBoundHoldsAndSizeShrinksWithK) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const Roadmap g = randomGraph(seed);
    std::size_t previous = g.edgeCount() + 1;
    for (unsigned k : {1u, 2u, 3u, 5u}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << " k " << k);
      const Roadmap h = baswanaSenSpanner(g, {k, seed});
      expectStretch(g, h, 2.0 * k - 1);
      EXPECT_EQ(componentCount(h), componentCount(g));
      EXPECT_LE(h.edgeCount(), previous);
      previous = h.edgeCount();
    }
    EXPECT_LT(previous, g.edgeCount() * 3 / 4);  // small graphs: O(k n^(1+1/k)) is near |E|
  }
}

TEST(BaswanaSen, KOneReturnsTheGraphUnchanged) {
  const Roadmap g = randomGraph(4);
  EXPECT_EQ(baswanaSenSpanner(g, {1, 9}).edgeCount(), g.edgeCount());
}

TEST(BaswanaSen, SameSeedSameSpanner) {
  const Roadmap g = randomGraph(5);
  EXPECT_EQ(baswanaSenSpanner(g, {3, 7}).edgeCount(), baswanaSenSpanner(g, {3, 7}).edgeCount());
}

TEST(SpannerSettings, RejectsNonsense) {
  EXPECT_THROW(baswanaSenSpanner(Roadmap{}, {0, 1}), SettingsError);
}

}  // namespace
}  // namespace rsec
