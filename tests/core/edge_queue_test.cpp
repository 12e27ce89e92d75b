// The rules of RSEC's edge queue (detail/edge_queue.h): re-keys, and which parked
// edges each re-insertion rule brings back.
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "rsec/core/contraction/detail/edge_queue.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

// A path 0 - 1 - 2 - 3.
Roadmap path() {
  Roadmap g;
  for (int i = 0; i < 4; ++i) g.addVertex(at(i, 0));
  for (auto [u, v] : {std::pair{0, 1}, {1, 2}, {2, 3}}) g.addEdge(static_cast<VertexId>(u), static_cast<VertexId>(v));
  return g;
}

// A re-key pushes a queued edge again under its new key, and nothing else:
// not a parked edge, not an unchanged key, and key_of runs only when queued.
TEST(EdgeQueue, RekeyMovesOnlyAQueuedEdgeWhoseKeyChanged) {
  const Roadmap g = path();
  EdgeQueue q(Reinsertion::Off, 0);
  q.push(0, 1, 1.0);
  q.push(1, 2, 2.0);
  q.push(2, 3, 3.0);
  q.park(g, 0, 1);
  int evaluated = 0;
  const auto key = [&](double k) {
    return [&evaluated, k] {
      ++evaluated;
      return k;
    };
  };
  EXPECT_FALSE(q.rekey(0, 1, key(0.0)));  // parked
  EXPECT_FALSE(q.rekey(0, 3, key(0.0)));  // not an edge of the queue
  EXPECT_EQ(evaluated, 0);
  EXPECT_FALSE(q.rekey(1, 2, key(2.0)));  // same key: stays, with its ticket
  EXPECT_TRUE(q.rekey(2, 3, key(0.5)));
  EXPECT_EQ(evaluated, 2);
  std::vector<std::pair<VertexId, VertexId>> order;
  while (const auto e = q.pop(g)) order.emplace_back(e->u, e->v);
  const std::vector<std::pair<VertexId, VertexId>> want{{2, 3}, {1, 2}};
  EXPECT_EQ(order, want);
}

// The paper's rule brings a parked edge back every time; the changed rule
// only while it has re-draws left, and whenever its blocker goes.
TEST(EdgeQueue, TheChangedRuleRetriesOnReDrawsAndWhenTheBlockerGoes) {
  const Roadmap g = path();
  EdgeQueue paper(Reinsertion::Paper, 0), changed(Reinsertion::Changed, 1);
  for (EdgeQueue* q : {&paper, &changed}) {
    q->push(0, 1, 1.0);
    q->park(g, 0, 1, VertexId{2});
  }
  EXPECT_EQ(paper.takeParked(g, 1), std::vector<VertexId>{0});
  EXPECT_EQ(changed.takeParked(g, 1), std::vector<VertexId>{0});  // its one re-draw
  for (EdgeQueue* q : {&paper, &changed}) q->park(g, 0, 1, VertexId{2});
  EXPECT_EQ(paper.takeParked(g, 0), std::vector<VertexId>{1});
  EXPECT_TRUE(changed.takeParked(g, 0).empty());  // no re-draw left
  EXPECT_TRUE(changed.takeBlockedBy(g, 3).empty());
  const std::vector<std::pair<VertexId, VertexId>> back{{0, 1}};
  EXPECT_EQ(changed.takeBlockedBy(g, 2), back);  // its blocker went
  EXPECT_TRUE(changed.takeBlockedBy(g, 2).empty());
  EXPECT_TRUE(paper.takeBlockedBy(g, 2).empty());  // the paper's rule keeps no blockers
  EdgeQueue off(Reinsertion::Off, 5);
  off.park(g, 0, 1, VertexId{2});
  EXPECT_TRUE(off.takeParked(g, 0).empty());
  EXPECT_TRUE(off.takeBlockedBy(g, 2).empty());
}

// An edge retried and refused by another neighbour since is not brought
// back by its old blocker's going.
TEST(EdgeQueue, AnEdgeComesBackOnlyForItsLastBlocker) {
  const Roadmap g = path();
  EdgeQueue q(Reinsertion::Changed, 2);
  q.push(1, 2, 1.0);
  q.park(g, 1, 2, VertexId{0});
  ASSERT_EQ(q.takeParked(g, 1), std::vector<VertexId>{2});
  q.push(1, 2, 1.0);
  q.park(g, 1, 2, VertexId{3});
  EXPECT_TRUE(q.takeBlockedBy(g, 0).empty());
  EXPECT_EQ(q.takeBlockedBy(g, 3).size(), 1u);
}

// The queue's table of edges holds what std::unordered_map would under any
// mix of inserts, lookups and erases, through growth and the backward shifts
// of deletion (keys crowded on few vertices collide often).
TEST(EdgeTable, HoldsWhatAMapHolds) {
  detail::EdgeTable<std::uint32_t> table;
  std::unordered_map<std::uint64_t, std::uint32_t> want;
  std::mt19937 rng(7);
  std::uniform_int_distribution<VertexId> vertex(0, 60);
  for (std::uint32_t step = 0; step < 20000; ++step) {
    const VertexId u = vertex(rng), v = vertex(rng);
    if (u == v) continue;
    const std::uint64_t key = edgeKey(u, v);
    switch (step % 3) {
      case 0:
        table.insert(key, step) += 1;
        want.try_emplace(key, step).first->second += 1;
        break;
      case 1:
        table.erase(key);
        want.erase(key);
        break;
      default:
        if (std::uint32_t* found = table.find(key)) *found += 2;
        if (const auto it = want.find(key); it != want.end()) it->second += 2;
    }
    ASSERT_EQ(table.size(), want.size());
  }
  for (VertexId u = 0; u <= 60; ++u)
    for (VertexId v = u + 1; v <= 60; ++v) {
      const auto it = want.find(edgeKey(u, v));
      const std::uint32_t* found = table.find(edgeKey(u, v));
      ASSERT_EQ(found != nullptr, it != want.end()) << u << " " << v;
      if (found) {
        EXPECT_EQ(*found, it->second) << u << " " << v;
      }
    }
}

}  // namespace
}  // namespace rsec
