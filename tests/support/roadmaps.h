#pragma once
// Comparing whole roadmaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "rsec/core/graph/roadmap.h"

namespace rsec::test {

inline bool sameState(const State& a, const State& b) { return a.t == b.t && a.q.coeffs() == b.q.coeffs(); }
inline bool sameState(const JointState& a, const JointState& b) { return a == b; }

// Every vertex (state, ancestors) and edge (weight) the same, bit for bit.
template <class Metric>
void expectIdentical(const BasicRoadmap<Metric>& a, const BasicRoadmap<Metric>& b) {
  ASSERT_EQ(a.idBound(), b.idBound());
  ASSERT_EQ(a.edgeCount(), b.edgeCount());
  for (VertexId v = 0; v < a.idBound(); ++v) {
    ASSERT_EQ(a.alive(v), b.alive(v));
    if (!a.alive(v)) continue;
    ASSERT_TRUE(sameState(a.state(v), b.state(v))) << "vertex " << v;
    ASSERT_TRUE(std::ranges::equal(a.ancestors(v), b.ancestors(v)));
    const auto na = a.neighbors(v), nb = b.neighbors(v);
    ASSERT_TRUE(std::equal(na.begin(), na.end(), nb.begin(), nb.end(),
                           [](const Neighbor& x, const Neighbor& y) { return x.id == y.id && x.weight == y.weight; }));
  }
}

// FNV-1a over the structure of a roadmap in id order: vertex count, each
// vertex's ancestors and neighbours. Any change of what an algorithm decides
// changes it; it does not depend on the last bits of floating-point states.
template <class Metric>
std::uint64_t structureDigest(const BasicRoadmap<Metric>& g) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto mix = [&](std::uint64_t x) {
    for (int i = 0; i < 8; ++i, x >>= 8) h = (h ^ (x & 0xff)) * 0x100000001b3ULL;
  };
  const BasicRoadmap<Metric> c = g.compacted();
  mix(c.vertexCount());
  for (VertexId v = 0; v < c.idBound(); ++v) {
    mix(0xa0 + c.ancestors(v).size());
    for (VertexId a : c.ancestors(v)) mix(a);
    mix(0xe0 + c.degree(v));
    for (const auto& n : c.neighbors(v)) mix(n.id);
  }
  return h;
}

}  // namespace rsec::test
