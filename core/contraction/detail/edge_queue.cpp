#include "rsec/core/contraction/detail/edge_queue.h"

#include <algorithm>
#include <unordered_set>

namespace rsec {

void EdgeQueue::heapPush(const QueueEntry& e) {
  heap_.push_back(e);
  std::push_heap(heap_.begin(), heap_.end(), After{});
}

void EdgeQueue::heapPop() {
  std::pop_heap(heap_.begin(), heap_.end(), After{});
  heap_.pop_back();
}

void EdgeQueue::compact() {
  constexpr std::size_t kSlack = 4096;
  if (heap_.size() <= 2 * edges_.size() + kSlack) return;
  std::erase_if(heap_, [&](const QueueEntry& e) {
    const EdgeState* edge = edges_.find(edgeKey(e.u, e.v));
    return !edge || edge->ticket != e.ticket;
  });
  std::make_heap(heap_.begin(), heap_.end(), After{});
}

void EdgeQueue::push(VertexId u, VertexId v, double key) {
  renew(edges_.insert(edgeKey(u, v)), u, v, key);
}

// compact() reads edges_ but never changes it, so `edge` stays valid.
void EdgeQueue::renew(EdgeState& edge, VertexId u, VertexId v, double key) {
  edge.ticket = next_ticket_++;
  edge.key = key;
  heapPush(QueueEntry{key, edge.ticket, u, v});
  compact();
}

void EdgeQueue::putBack(const QueueEntry& e) { heapPush(e); }

bool EdgeQueue::live(const RoadmapGraph& g, const QueueEntry& e) const {
  if (!g.alive(e.u) || !g.alive(e.v)) return false;
  const EdgeState* edge = edges_.find(edgeKey(e.u, e.v));
  return edge && edge->ticket == e.ticket;
}

const QueueEntry* EdgeQueue::peek(const RoadmapGraph& g) {
  while (!heap_.empty() && !live(g, heap_.front())) heapPop();
  return heap_.empty() ? nullptr : &heap_.front();
}

std::optional<QueueEntry> EdgeQueue::pop(const RoadmapGraph& g) {
  if (!peek(g)) return std::nullopt;
  const QueueEntry e = heap_.front();
  heapPop();
  return e;
}

EdgeQueue::History EdgeQueue::history(VertexId u, VertexId v) const {
  const EdgeState* e = edges_.find(edgeKey(u, v));
  if (!e) return {};
  return {e->tries, e->blocker == kNoVertex ? std::nullopt : std::optional<VertexId>(e->blocker)};
}

void EdgeQueue::countTry(VertexId u, VertexId v) { ++edges_.insert(edgeKey(u, v)).tries; }

void EdgeQueue::park(const RoadmapGraph& g, VertexId u, VertexId v, std::optional<VertexId> blocker) {
  EdgeState& edge = edges_.insert(edgeKey(u, v));
  edge.ticket = kParked;
  if (blocker) edge.blocker = *blocker;
  if (rule_ == Reinsertion::Off) return;
  if (rule_ == Reinsertion::Changed && blocker) blocked_by_[*blocker].push_back(edgeKey(u, v));
  if (!redrawLeft(edge)) return;  // only its blocker's going can bring it back
  remember(g, u, v);
  remember(g, v, u);
}

// A list may hold repeats (an edge parked again after a retry through its
// other end) and ends whose edge is gone. Trimming both, keeping first
// occurrences (their order is the order of re-insertion), bounds a list by
// its vertex's degree once it outgrows it: O(|E|) in total.
void EdgeQueue::remember(const RoadmapGraph& g, VertexId x, VertexId other) {
  if (parked_with_.size() <= x) parked_with_.resize(g.idBound());
  auto& list = parked_with_[x];
  list.push_back(other);
  if (list.size() <= 2 * g.degree(x) + 8) return;
  std::unordered_set<VertexId> seen;
  std::erase_if(list, [&](VertexId y) { return !g.hasEdge(x, y) || !seen.insert(y).second; });
}

std::vector<VertexId> EdgeQueue::takeParked(const RoadmapGraph& g, VertexId x) {
  if (x >= parked_with_.size()) return {};
  std::vector<VertexId> out;
  for (VertexId y : parked_with_[x]) {
    EdgeState* edge = edges_.find(edgeKey(x, y));
    if (!edge || edge->ticket != kParked || !g.hasEdge(x, y) || !redrawLeft(*edge)) continue;
    edge->redraws += rule_ == Reinsertion::Changed;
    edge->ticket = kUnparked;  // the caller's push gives the real ticket
    out.push_back(y);
  }
  parked_with_[x].clear();
  return out;
}

std::vector<std::pair<VertexId, VertexId>> EdgeQueue::takeBlockedBy(const RoadmapGraph& g, VertexId gone) {
  const auto list = blocked_by_.find(gone);
  if (list == blocked_by_.end()) return {};
  std::vector<std::pair<VertexId, VertexId>> out;
  for (const std::uint64_t key : list->second) {
    const auto u = static_cast<VertexId>(key >> 32), v = static_cast<VertexId>(key);
    EdgeState* edge = edges_.find(key);
    // Still parked, with `gone` its last blocker: not retried and blocked by another since.
    if (!edge || edge->ticket != kParked || edge->blocker != gone || !g.hasEdge(u, v)) continue;
    edge->ticket = kUnparked;
    out.emplace_back(u, v);
  }
  blocked_by_.erase(list);
  return out;
}

void EdgeQueue::forget(const RoadmapGraph& g, VertexId x) {
  for (const auto& n : g.neighbors(x)) edges_.erase(edgeKey(x, n.id));
  if (x < parked_with_.size()) parked_with_[x] = {};
}

}  // namespace rsec
