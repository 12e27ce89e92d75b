#include "rsec/core/graph/roadmap.h"

#include <algorithm>
#include <stdexcept>

namespace rsec {

namespace {

auto lowerBound(std::vector<Neighbor>& adj, VertexId id) {
  return std::lower_bound(adj.begin(), adj.end(), id, [](const Neighbor& n, VertexId x) { return n.id < x; });
}

}  // namespace

VertexId RoadmapGraph::addSlot(std::vector<VertexId> ancestors) {
  slots_.push_back(Slot{{}, std::move(ancestors), true});
  ++vertex_count_;
  return static_cast<VertexId>(slots_.size() - 1);
}

template <class Metric>
VertexId BasicRoadmap<Metric>::addVertex(const State& s) {
  const auto original = static_cast<VertexId>(originals_.size());
  originals_.push_back(s);
  return addVertex(s, {original});
}

template <class Metric>
VertexId BasicRoadmap<Metric>::addVertex(const State& s, std::vector<VertexId> ancestors) {
  states_.push_back(s);
  return addSlot(std::move(ancestors));
}

template <class Metric>
VertexId BasicRoadmap<Metric>::splitOffAncestor(VertexId owner, VertexId a) {
  auto& anc = slots_[owner].ancestors;
  if (anc.size() == 1 && anc[0] == a) return owner;
  std::erase(anc, a);
  return addVertex(originals_[a], {a});
}

template <class Metric>
bool BasicRoadmap<Metric>::addEdge(VertexId u, VertexId v) {
  return alive(u) && alive(v) && addEdge(u, v, distance(state(u), state(v)));
}

bool RoadmapGraph::addEdge(VertexId u, VertexId v, double w) {
  if (u == v || !alive(u) || !alive(v)) return false;
  auto& au = slots_[u].adjacency;
  auto it = lowerBound(au, v);
  if (it != au.end() && it->id == v) return false;
  au.insert(it, Neighbor{v, w});
  auto& av = slots_[v].adjacency;
  av.insert(lowerBound(av, u), Neighbor{u, w});
  ++edge_count_;
  return true;
}

void RoadmapGraph::unlink(VertexId from, VertexId gone) {
  auto& adj = slots_[from].adjacency;
  auto it = lowerBound(adj, gone);
  if (it != adj.end() && it->id == gone) adj.erase(it);
}

void RoadmapGraph::removeEdge(VertexId u, VertexId v) {
  if (!hasEdge(u, v)) return;
  unlink(u, v);
  unlink(v, u);
  --edge_count_;
}

void RoadmapGraph::removeVertex(VertexId v) {
  if (!alive(v)) return;
  for (const auto& n : slots_[v].adjacency) unlink(n.id, v);
  edge_count_ -= slots_[v].adjacency.size();
  slots_[v].adjacency.clear();
  slots_[v].adjacency.shrink_to_fit();
  slots_[v].ancestors.clear();
  slots_[v].ancestors.shrink_to_fit();
  slots_[v].alive = false;
  --vertex_count_;
}

VertexId RoadmapGraph::contractSlots(VertexId u, VertexId v, std::span<const VertexId> joined,
                                     std::span<const double> weights) {
  // The larger list is moved, not copied, and the smaller appended: each
  // original id is then copied O(log n) times over a whole sparsification,
  // where a sorted merge copied a growing vertex's whole list every time.
  auto* larger = &slots_[u].ancestors;
  auto* smaller = &slots_[v].ancestors;
  if (larger->size() < smaller->size()) std::swap(larger, smaller);
  std::vector<VertexId> ancestors = std::move(*larger);
  ancestors.insert(ancestors.end(), smaller->begin(), smaller->end());
  removeVertex(u);
  removeVertex(v);
  const VertexId id = addSlot(std::move(ancestors));
  auto& adj = slots_[id].adjacency;
  adj.reserve(joined.size());
  for (std::size_t i = 0; i < joined.size(); ++i) {
    adj.push_back(Neighbor{joined[i], weights[i]});
    slots_[joined[i]].adjacency.push_back(Neighbor{id, weights[i]});  // id is the largest: stays sorted
  }
  edge_count_ += joined.size();
  return id;
}

template <class Metric>
VertexId BasicRoadmap<Metric>::contract(VertexId u, VertexId v, const State& p, std::span<const VertexId> joined) {
  if (!hasEdge(u, v)) throw std::logic_error("contract: (u, v) is not an edge");
  std::vector<double> weights;
  weights.reserve(joined.size());
  for (VertexId w : joined) weights.push_back(distance(p, state(w)));
  states_.push_back(p);
  return contractSlots(u, v, joined, weights);
}

bool RoadmapGraph::hasEdge(VertexId u, VertexId v) const {
  if (!alive(u) || !alive(v)) return false;
  const auto& a = slots_[u].adjacency.size() <= slots_[v].adjacency.size() ? slots_[u].adjacency : slots_[v].adjacency;
  const VertexId other = &a == &slots_[u].adjacency ? v : u;
  auto it = std::lower_bound(a.begin(), a.end(), other, [](const Neighbor& n, VertexId x) { return n.id < x; });
  return it != a.end() && it->id == other;
}

std::vector<VertexId> RoadmapGraph::vertexIds() const {
  std::vector<VertexId> ids;
  ids.reserve(vertex_count_);
  for (VertexId v = 0; v < slots_.size(); ++v)
    if (slots_[v].alive) ids.push_back(v);
  return ids;
}

void RoadmapGraph::forEachEdge(const std::function<void(VertexId, VertexId, double)>& fn) const {
  for (VertexId u = 0; u < slots_.size(); ++u)
    for (const auto& n : slots_[u].adjacency)
      if (u < n.id) fn(u, n.id, n.weight);
}

std::vector<VertexId> RoadmapGraph::neighborUnion(VertexId u, VertexId v) const {
  const auto& a = slots_[u].adjacency;
  const auto& b = slots_[v].adjacency;
  std::vector<VertexId> out;
  out.reserve(a.size() + b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    VertexId next;
    if (j == b.size() || (i < a.size() && a[i].id < b[j].id)) {
      next = a[i++].id;
    } else if (i == a.size() || b[j].id < a[i].id) {
      next = b[j++].id;
    } else {
      next = a[i].id;
      ++i, ++j;
    }
    if (next != u && next != v) out.push_back(next);
  }
  return out;
}

namespace {

// Calls fn(id) for every id in both sorted adjacency lists.
template <typename Fn>
void forEachCommon(std::span<const Neighbor> a, std::span<const Neighbor> b, Fn&& fn) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i].id < b[j].id) ++i;
    else if (b[j].id < a[i].id) ++j;
    else fn(a[i].id), ++i, ++j;
  }
}

}  // namespace

std::size_t RoadmapGraph::commonNeighborCount(VertexId u, VertexId v) const {
  std::size_t common = 0;
  forEachCommon(neighbors(u), neighbors(v), [&](VertexId) { ++common; });
  return common;
}

std::vector<VertexId> RoadmapGraph::commonNeighbors(VertexId u, VertexId v) const {
  std::vector<VertexId> out;
  forEachCommon(neighbors(u), neighbors(v), [&](VertexId w) { out.push_back(w); });
  return out;
}

void RoadmapGraph::compactInto(RoadmapGraph& out, std::vector<VertexId>& renumber) const {
  renumber.assign(slots_.size(), 0);
  for (VertexId v = 0; v < slots_.size(); ++v) {
    if (!slots_[v].alive) continue;
    std::vector<VertexId> ancestors = slots_[v].ancestors;
    std::ranges::sort(ancestors);
    renumber[v] = out.addSlot(std::move(ancestors));
  }
  for (VertexId u = 0; u < slots_.size(); ++u) {
    if (!slots_[u].alive) continue;
    auto& adj = out.slots_[renumber[u]].adjacency;
    adj.reserve(slots_[u].adjacency.size());
    // Renumbering keeps id order, so the lists stay sorted.
    for (const auto& n : slots_[u].adjacency) adj.push_back(Neighbor{renumber[n.id], n.weight});
  }
  out.edge_count_ = edge_count_;
}

template <class Metric>
BasicRoadmap<Metric> BasicRoadmap<Metric>::compacted() const {
  BasicRoadmap out(metric_);
  out.originals_ = originals_;
  std::vector<VertexId> renumber;
  compactInto(out, renumber);
  out.states_.reserve(out.idBound());
  for (VertexId v = 0; v < slots_.size(); ++v)
    if (slots_[v].alive) out.states_.push_back(states_[v]);
  return out;
}

template class BasicRoadmap<SE3Metric>;
template class BasicRoadmap<JointSpace>;

}  // namespace rsec
