#pragma once
// An undirected roadmap built for edge contraction, in any space. Each vertex keeps its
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

#include "rsec/core/space/joint_space.h"
#include "rsec/core/space/se3_space.h"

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

// The graph of a roadmap without its states: ids, sorted adjacency with the
// edges' weights, and each vertex's original ancestors. What reads only the
// graph (edge orders, the queue, spanners' clustering) takes this.
class RoadmapGraph {
 public:
  // False (and no change) for a self-loop or an existing edge; the weight is
  // the ends' distance (or one read from a file, checkRoadmap compares it).
  bool addEdge(VertexId u, VertexId v, double weight);
  void removeEdge(VertexId u, VertexId v);
  void removeVertex(VertexId v);

  bool alive(VertexId v) const { return v < slots_.size() && slots_[v].alive; }
  std::span<const Neighbor> neighbors(VertexId v) const { return slots_[v].adjacency; }
  // v's original ancestors: sorted after compacted() (and in a loaded file),
  // in merge order while contractions run.
  std::span<const VertexId> ancestors(VertexId v) const { return slots_[v].ancestors; }
  std::size_t degree(VertexId v) const { return slots_[v].adjacency.size(); }
  bool hasEdge(VertexId u, VertexId v) const;

  std::size_t vertexCount() const { return vertex_count_; }
  std::size_t edgeCount() const { return edge_count_; }
  std::size_t idBound() const { return slots_.size(); }  // every id is below this
  std::vector<VertexId> vertexIds() const;
  // Each edge once, u < v, in increasing (u, v) order.
  void forEachEdge(const std::function<void(VertexId u, VertexId v, double w)>& fn) const;

  // Sorted N(u) ∪ N(v) without u and v.
  std::vector<VertexId> neighborUnion(VertexId u, VertexId v) const;
  std::size_t commonNeighborCount(VertexId u, VertexId v) const;
  // Sorted N(u) ∩ N(v).
  std::vector<VertexId> commonNeighbors(VertexId u, VertexId v) const;

 protected:
  struct Slot {
    std::vector<Neighbor> adjacency;  // sorted by id
    std::vector<VertexId> ancestors;  // original ids (see ancestors())
    bool alive = true;
  };
  VertexId addSlot(std::vector<VertexId> ancestors);
  // Edge contraction's graph part: u and v go, a new vertex with their
  // ancestors joins `joined` with the given weights.
  VertexId contractSlots(VertexId u, VertexId v, std::span<const VertexId> joined, std::span<const double> weights);
  // The graph renumbered densely in id order (`renumber` gets old -> new).
  void compactInto(RoadmapGraph& out, std::vector<VertexId>& renumber) const;

  std::vector<Slot> slots_;

 private:
  void unlink(VertexId from, VertexId gone);

  std::size_t vertex_count_ = 0;
  std::size_t edge_count_ = 0;
};

// A roadmap in a space: the graph, each vertex's state, and the states of
// the original vertices (for the drift bound). `Metric` gives the distance
// that weighs new edges: SE3Metric, or the JointSpace itself.
template <class Metric>
class BasicRoadmap : public RoadmapGraph {
 public:
  using State = typename Metric::State;

  BasicRoadmap() = default;  // for a metric without parameters (SE3Metric)
  explicit BasicRoadmap(Metric metric) : metric_(std::move(metric)) {}

  const Metric& metric() const { return metric_; }
  double distance(const State& a, const State& b) const { return metric_.distance(a, b); }

  // An original vertex: its own single ancestor, numbered by insertion order.
  VertexId addVertex(const State& s);
  // A vertex with the given original ancestors.
  VertexId addVertex(const State& s, std::vector<VertexId> ancestors);
  using RoadmapGraph::addEdge;
  // Weighted by the ends' distance.
  bool addEdge(VertexId u, VertexId v);
  // Edge contraction of (u, v) to p: p joins the vertices in `joined`
  // (sorted, a subset of neighborUnion(u, v); a relaxed contraction leaves
  // some out), u and v go, p inherits their ancestors.
  VertexId contract(VertexId u, VertexId v, const State& p, std::span<const VertexId> joined);
  // The paper's contraction: p joins every neighbour of u and v.
  VertexId contract(VertexId u, VertexId v, const State& p) { return contract(u, v, p, neighborUnion(u, v)); }
  // A vertex at original vertex a's state, with a as its only ancestor: a
  // leaves the ancestors of `owner`, which holds it. Its owner itself when a
  // is the owner's only ancestor.
  VertexId splitOffAncestor(VertexId owner, VertexId a);

  const State& state(VertexId v) const { return states_[v]; }
  std::size_t originalCount() const { return originals_.size(); }
  // The state of original vertex a (as numbered in ancestors()).
  const State& originalState(VertexId a) const { return originals_[a]; }
  // Dense renumbering in id order; ancestors keep their original numbers, sorted.
  BasicRoadmap compacted() const;
  // The original vertices a loaded roadmap descends from.
  void setOriginals(std::vector<State> originals) { originals_ = std::move(originals); }
  std::span<const State> originals() const { return originals_; }

 private:
  Metric metric_{};
  std::vector<State> states_;     // by id
  std::vector<State> originals_;  // states of the original vertices, for the drift bound
};

// The rigid body's roadmap, and a robot's in its joint space.
using Roadmap = BasicRoadmap<SE3Metric>;
using JointRoadmap = BasicRoadmap<JointSpace>;

// Roadmap size for the compression factor: dof·|V| + 3·|E| (paper, Sec. IV).
template <class Metric>
double roadmapSize(const BasicRoadmap<Metric>& g) {
  return g.metric().dimension() * static_cast<double>(g.vertexCount()) + 3.0 * static_cast<double>(g.edgeCount());
}

}  // namespace rsec
