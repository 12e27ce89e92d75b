#pragma once
// An undirected roadmap built for edge contraction. Each vertex keeps its
// neighbours sorted by id, so union and intersection of two neighbour sets are
// linear merges; new vertices get the largest id, so joining one to a
// neighbour is an append. Ids stay stable (and become sparse) through
// contractions; compacted() renumbers them densely.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "rsec/core/se3_space.h"

namespace rsec {

using VertexId = std::uint32_t;
// No vertex: what an unset link or slot holds.
inline constexpr VertexId kNoVertex = std::numeric_limits<VertexId>::max();

struct Neighbor {
  VertexId id;
  double weight;  // the space distance between the two ends
};

// Whether a stored weight is the distance d it should record (within the
// rounding of another implementation; false for NaN).
inline bool weightAgrees(double weight, double d) { return std::fabs(d - weight) <= 1e-9 * std::max(1.0, d); }

class Roadmap {
 public:
  // An original vertex: its own single ancestor, numbered by insertion order.
  VertexId addVertex(const State& s);
  // A vertex with the given original ancestors.
  VertexId addVertex(const State& s, std::vector<VertexId> ancestors);
  // False (and no change) for a self-loop or an existing edge.
  bool addEdge(VertexId u, VertexId v);
  // As addEdge, with a weight read from a file (checkRoadmap compares it with the distance).
  bool addEdge(VertexId u, VertexId v, double weight);
  void removeEdge(VertexId u, VertexId v);
  void removeVertex(VertexId v);
  // Edge contraction of (u, v) to p: p joins the vertices in `joined`
  // (sorted, a subset of neighborUnion(u, v); a relaxed contraction leaves
  // some out), u and v go, p inherits their ancestors.
  VertexId contract(VertexId u, VertexId v, const State& p, std::span<const VertexId> joined);
  // A vertex at original vertex a's state, with a as its only ancestor: a
  // leaves the ancestors of `owner`, which holds it. Its owner itself when a
  // is the owner's only ancestor.
  VertexId splitOffAncestor(VertexId owner, VertexId a);
  // The paper's contraction: p joins every neighbour of u and v.
  VertexId contract(VertexId u, VertexId v, const State& p) { return contract(u, v, p, neighborUnion(u, v)); }

  bool alive(VertexId v) const { return v < slots_.size() && slots_[v].alive; }
  const State& state(VertexId v) const { return slots_[v].state; }
  std::span<const Neighbor> neighbors(VertexId v) const { return slots_[v].adjacency; }
  // v's original ancestors: sorted after compacted() (and in a loaded file),
  // in merge order while contractions run.
  std::span<const VertexId> ancestors(VertexId v) const { return slots_[v].ancestors; }
  std::size_t degree(VertexId v) const { return slots_[v].adjacency.size(); }
  bool hasEdge(VertexId u, VertexId v) const;

  std::size_t vertexCount() const { return vertex_count_; }
  std::size_t edgeCount() const { return edge_count_; }
  std::size_t idBound() const { return slots_.size(); }  // every id is below this
  std::size_t originalCount() const { return originals_.size(); }
  // The state of original vertex a (as numbered in ancestors()).
  const State& originalState(VertexId a) const { return originals_[a]; }
  std::vector<VertexId> vertexIds() const;
  // Each edge once, u < v, in increasing (u, v) order.
  void forEachEdge(const std::function<void(VertexId u, VertexId v, double w)>& fn) const;

  // Sorted N(u) ∪ N(v) without u and v.
  std::vector<VertexId> neighborUnion(VertexId u, VertexId v) const;
  std::size_t commonNeighborCount(VertexId u, VertexId v) const;
  // Sorted N(u) ∩ N(v).
  std::vector<VertexId> commonNeighbors(VertexId u, VertexId v) const;

  // Dense renumbering in id order; ancestors keep their original numbers, sorted.
  Roadmap compacted() const;
  // The original vertices a loaded roadmap descends from.
  void setOriginals(std::vector<State> originals) { originals_ = std::move(originals); }
  std::span<const State> originals() const { return originals_; }

 private:
  struct Slot {
    State state;
    std::vector<Neighbor> adjacency;  // sorted by id
    std::vector<VertexId> ancestors;  // original ids (see ancestors())
    bool alive = true;
  };
  void unlink(VertexId from, VertexId gone);

  std::vector<Slot> slots_;
  std::size_t vertex_count_ = 0;
  std::size_t edge_count_ = 0;
  std::vector<State> originals_;  // states of the original vertices, for the drift bound
};

// Roadmap size for the compression factor: dof·|V| + 3·|E| (paper, Sec. IV).
inline double roadmapSize(const Roadmap& g) {
  return SE3Space::kDof * static_cast<double>(g.vertexCount()) + 3.0 * static_cast<double>(g.edgeCount());
}

}  // namespace rsec
