#include "rsec/core/roadmap.h"

#include <algorithm>
#include <stdexcept>

namespace rsec {

namespace {

auto lowerBound(std::vector<Neighbor>& adj, VertexId id) {
  return std::lower_bound(adj.begin(), adj.end(), id, [](const Neighbor& n, VertexId x) { return n.id < x; });
}

}  // namespace

VertexId Roadmap::addVertex(const State& s) {
  const auto original = static_cast<VertexId>(originals_.size());
  originals_.push_back(s);
  return addVertex(s, {original});
}

VertexId Roadmap::addVertex(const State& s, std::vector<VertexId> ancestors) {
  slots_.push_back(Slot{s, {}, std::move(ancestors), true});
  ++vertex_count_;
  return static_cast<VertexId>(slots_.size() - 1);
}

VertexId Roadmap::splitOffAncestor(VertexId owner, VertexId a) {
  auto& anc = slots_[owner].ancestors;
  if (anc.size() == 1 && anc[0] == a) return owner;
  std::erase(anc, a);
  return addVertex(originals_[a], {a});
}

bool Roadmap::addEdge(VertexId u, VertexId v) {
  return alive(u) && alive(v) && addEdge(u, v, SE3Space::distance(state(u), state(v)));
}

bool Roadmap::addEdge(VertexId u, VertexId v, double w) {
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

void Roadmap::unlink(VertexId from, VertexId gone) {
  auto& adj = slots_[from].adjacency;
  auto it = lowerBound(adj, gone);
  if (it != adj.end() && it->id == gone) adj.erase(it);
}

void Roadmap::removeEdge(VertexId u, VertexId v) {
  if (!hasEdge(u, v)) return;
  unlink(u, v);
  unlink(v, u);
  --edge_count_;
}

void Roadmap::removeVertex(VertexId v) {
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

VertexId Roadmap::contract(VertexId u, VertexId v, const State& p, std::span<const VertexId> joined) {
  if (!hasEdge(u, v)) throw std::logic_error("contract: (u, v) is not an edge");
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
  const VertexId id = addVertex(p, std::move(ancestors));
  auto& adj = slots_[id].adjacency;
  adj.reserve(joined.size());
  for (VertexId w : joined) {
    const double weight = SE3Space::distance(p, state(w));
    adj.push_back(Neighbor{w, weight});
    slots_[w].adjacency.push_back(Neighbor{id, weight});  // id is the largest: stays sorted
  }
  edge_count_ += joined.size();
  return id;
}

bool Roadmap::hasEdge(VertexId u, VertexId v) const {
  if (!alive(u) || !alive(v)) return false;
  const auto& a = slots_[u].adjacency.size() <= slots_[v].adjacency.size() ? slots_[u].adjacency : slots_[v].adjacency;
  const VertexId other = &a == &slots_[u].adjacency ? v : u;
  auto it = std::lower_bound(a.begin(), a.end(), other, [](const Neighbor& n, VertexId x) { return n.id < x; });
  return it != a.end() && it->id == other;
}

std::vector<VertexId> Roadmap::vertexIds() const {
  std::vector<VertexId> ids;
  ids.reserve(vertex_count_);
  for (VertexId v = 0; v < slots_.size(); ++v)
    if (slots_[v].alive) ids.push_back(v);
  return ids;
}

void Roadmap::forEachEdge(const std::function<void(VertexId, VertexId, double)>& fn) const {
  for (VertexId u = 0; u < slots_.size(); ++u)
    for (const auto& n : slots_[u].adjacency)
      if (u < n.id) fn(u, n.id, n.weight);
}

std::vector<VertexId> Roadmap::neighborUnion(VertexId u, VertexId v) const {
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

std::size_t Roadmap::commonNeighborCount(VertexId u, VertexId v) const {
  std::size_t common = 0;
  forEachCommon(neighbors(u), neighbors(v), [&](VertexId) { ++common; });
  return common;
}

std::vector<VertexId> Roadmap::commonNeighbors(VertexId u, VertexId v) const {
  std::vector<VertexId> out;
  forEachCommon(neighbors(u), neighbors(v), [&](VertexId w) { out.push_back(w); });
  return out;
}

Roadmap Roadmap::compacted() const {
  std::vector<VertexId> renumber(slots_.size(), 0);
  Roadmap out;
  out.originals_ = originals_;
  for (VertexId v = 0; v < slots_.size(); ++v) {
    if (!slots_[v].alive) continue;
    std::vector<VertexId> ancestors = slots_[v].ancestors;
    std::ranges::sort(ancestors);
    renumber[v] = out.addVertex(slots_[v].state, std::move(ancestors));
  }
  for (VertexId u = 0; u < slots_.size(); ++u) {
    if (!slots_[u].alive) continue;
    auto& adj = out.slots_[renumber[u]].adjacency;
    adj.reserve(slots_[u].adjacency.size());
    // Renumbering keeps id order, so the lists stay sorted.
    for (const auto& n : slots_[u].adjacency) adj.push_back(Neighbor{renumber[n.id], n.weight});
  }
  out.edge_count_ = edge_count_;
  return out;
}

}  // namespace rsec
