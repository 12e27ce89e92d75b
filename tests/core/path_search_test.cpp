// A* over roadmap weights gives exactly Dijkstra's lengths, on random
// roadmaps with large rotations and with rotations below the SO(3)
// distance's small-angle clamp.
#include <gtest/gtest.h>

#include <algorithm>
#include <queue>

#include "rsec/core/graph/path_search.h"
#include "rsec/core/base/random.h"

namespace rsec {
namespace {

// The reference: plain Dijkstra from the sources, best over the targets.
std::optional<double> dijkstra(const Roadmap& g, const std::vector<PathEnd>& from, const std::vector<PathEnd>& to) {
  std::vector<double> dist(g.idBound(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, VertexId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const auto& s : from)
    if (s.cost < dist[s.vertex]) dist[s.vertex] = s.cost, open.push({s.cost, s.vertex});
  while (!open.empty()) {
    const auto [d, x] = open.top();
    open.pop();
    if (d > dist[x]) continue;
    for (const auto& n : g.neighbors(x))
      if (d + n.weight < dist[n.id]) dist[n.id] = d + n.weight, open.push({dist[n.id], n.id});
  }
  std::optional<double> best;
  for (const auto& t : to)
    if (dist[t.vertex] + t.cost < best.value_or(std::numeric_limits<double>::infinity())) best = dist[t.vertex] + t.cost;
  return best;
}

Roadmap randomRoadmap(std::uint64_t seed, double rotation_scale) {
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Roadmap g;
  for (int i = 0; i < 400; ++i) {
    State s;
    s.t = {10 * u(rng), 10 * u(rng), u(rng)};
    s.q = Eigen::Quaterniond(Eigen::AngleAxisd(rotation_scale * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized()));
    g.addVertex(s);
  }
  for (VertexId a = 0; a < 400; ++a)
    for (int e = 0; e < 3; ++e) g.addEdge(a, static_cast<VertexId>(rng() % 400));
  return g;
}

TEST(PathSearch, LengthsAreDijkstras) {
  for (double rotation : {3.0, 3e-5}) {  // large, and below the clamp of rotationDistance
    const Roadmap g = randomRoadmap(rotation > 1 ? 5 : 6, rotation);
    PathSearch search(g);
    Rng rng(7);
    int answered = 0;
    for (int q = 0; q < 200; ++q) {
      const VertexId s = rng() % 400, t = rng() % 400;
      // As a query's connections: a target's cost is at least its distance to the goal.
      const auto t2 = static_cast<VertexId>((t + 1) % 400);
      const std::vector<PathEnd> from{{s, 0.25}},
          to{{t, 0.5}, {t2, SE3Space::distance(g.state(t2), g.state(t)) + 0.25}};
      const auto want = dijkstra(g, from, to);
      const auto got = search.length(from, to, g.state(t));
      ASSERT_EQ(got.has_value(), want.has_value()) << q;
      if (want) {
        EXPECT_EQ(*got, *want) << q;
        ++answered;
      }
      const auto bounded = search.length(from, to, g.state(t), want.value_or(1.0) * 0.999);
      EXPECT_FALSE(bounded.has_value() && want) << "a limit below the shortest length finds nothing";
    }
    EXPECT_GT(answered, 150);
  }
}

TEST(PathSearch, PathIsAChainOfEdgesAsLongAsTheLength) {
  const Roadmap g = randomRoadmap(8, 3.0);
  PathSearch search(g);
  Rng rng(9);
  int answered = 0;
  for (int q = 0; q < 100; ++q) {
    const VertexId s = rng() % 400, t = rng() % 400;
    const std::vector<PathEnd> from{{s, 0.25}}, to{{t, 0.5}};
    const auto length = search.length(from, to, g.state(t));
    const auto found = search.path(from, to, g.state(t));
    ASSERT_EQ(found.has_value(), length.has_value()) << q;
    if (!found) continue;
    EXPECT_EQ(found->length, *length) << q;
    const auto* path = &found->vertices;
    ++answered;
    ASSERT_EQ(path->front(), s);
    ASSERT_EQ(path->back(), t);
    double sum = 0.25 + 0.5;
    for (std::size_t i = 1; i < path->size(); ++i) {
      const auto n = g.neighbors((*path)[i - 1]);
      const auto edge = std::find_if(n.begin(), n.end(), [&](const Neighbor& x) { return x.id == (*path)[i]; });
      ASSERT_NE(edge, n.end()) << "no edge " << (*path)[i - 1] << "-" << (*path)[i];
      sum += edge->weight;
    }
    EXPECT_NEAR(sum, *length, 1e-9 * *length) << q;
  }
  EXPECT_GT(answered, 50);
}

}  // namespace
}  // namespace rsec
