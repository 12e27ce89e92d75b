#pragma once
// The edge queue of RSEC (paper, Algorithm 3), with its rules:
//  - Every edge has at most one live entry, told by a ticket (the sequence
//    number of its latest push); an entry with an older ticket, or of an edge
//    that is gone, is dead and dropped when it comes up.
//  - An edge whose contraction failed is parked: it has no live entry until it
//    is pushed again. With re-insertion the queue remembers, per vertex, the
//    other ends of its parked edges, in the order they were parked; under
//    the `changed` rule (rsec_settings.h) also, per blocking neighbour, the
//    edges whose motion to it failed, and per edge how many of its retries
//    were new random points only (its re-draws).
//  - An edge counts its tries (committed attempts), which key its random
//    contraction point: a point drawn ahead of the commit is the same point.
//  - An edge parked for a blocked motion remembers the neighbour it was
//    blocked by, the suspect its next try checks first.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "rsec/core/contraction/detail/edge_table.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/contraction/rsec_settings.h"

namespace rsec {

// One number per undirected edge: the same for (u, v) and (v, u).
inline std::uint64_t edgeKey(VertexId u, VertexId v) {
  return (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
}

struct QueueEntry {
  double key;  // lower is contracted first
  std::uint64_t ticket;
  VertexId u, v;
  // Lower key first, then the older push.
  bool before(const QueueEntry& o) const { return key != o.key ? key < o.key : ticket < o.ticket; }
};

class EdgeQueue {
 public:
  // `redraws`: under the changed rule, the retries an edge gets while the
  // cause of its refusal stands.
  EdgeQueue(Reinsertion rule, unsigned redraws) : rule_(rule), redraws_(redraws) {}

  // Room for n edges: a dense roadmap's edges fill the queue at once.
  void reserve(std::size_t n) {
    edges_.reserve(n);
    heap_.reserve(n);
  }
  // The ticket the next push gets (FIFO order keys by it).
  std::uint64_t nextTicket() const { return next_ticket_; }
  // A new live entry; any older entry of the edge dies.
  void push(VertexId u, VertexId v, double key);
  // The first live entry, removed; nothing when the queue is empty.
  std::optional<QueueEntry> pop(const RoadmapGraph& g);
  // The first live entry, left in place.
  const QueueEntry* peek(const RoadmapGraph& g);
  // An entry popped but not processed goes back (it stays live).
  void putBack(const QueueEntry& e);

  bool live(const RoadmapGraph& g, const QueueEntry& e) const;
  // When the edge has a live entry and key_of() differs from its key, pushes
  // it again under that key (as push). True when it did. One lookup, and
  // key_of runs only for a queued edge.
  template <typename KeyOf>
  bool rekey(VertexId u, VertexId v, KeyOf&& key_of) {
    EdgeState* edge = edges_.find(edgeKey(u, v));
    if (!edge || edge->ticket == kParked) return false;
    const double key = key_of();
    if (key == edge->key) return false;
    renew(*edge, u, v, key);
    return true;
  }
  // What the edge's next attempt needs of its past, in one lookup.
  struct History {
    std::uint32_t tries = 0;
    std::optional<VertexId> suspect;
  };
  History history(VertexId u, VertexId v) const;
  void countTry(VertexId u, VertexId v);

  // `blocker`: the neighbour whose motion failed, if one did (else the last one is kept).
  void park(const RoadmapGraph& g, VertexId u, VertexId v, std::optional<VertexId> blocker = {});
  // x's parked edges that still exist (under the changed rule: with a
  // re-draw left, which they use), each unparked (the caller pushes it), in
  // parking order.
  std::vector<VertexId> takeParked(const RoadmapGraph& g, VertexId x);
  // Changed rule: the parked edges that still exist whose last try was
  // refused by a motion to `gone`, which a contraction just removed; each
  // unparked, in parking order.
  std::vector<std::pair<VertexId, VertexId>> takeBlockedBy(const RoadmapGraph& g, VertexId gone);
  // Drops all that is known of x's edges (x is about to be contracted away).
  void forget(const RoadmapGraph& g, VertexId x);

  std::size_t size() const { return heap_.size(); }  // entries, live or dead

 private:
  struct EdgeState {
    std::uint64_t ticket = 0;  // of the live entry, or kParked
    double key = 0;
    std::uint32_t tries = 0;
    VertexId blocker = kNoVertex;
    std::uint32_t redraws = 0;  // changed rule: retries taken while the refusal's cause stood
  };
  static constexpr std::uint64_t kParked = ~0ULL;
  static constexpr std::uint64_t kUnparked = ~0ULL - 1;  // taken from the parked lists, about to be pushed
  void remember(const RoadmapGraph& g, VertexId x, VertexId other);
  bool redrawLeft(const EdgeState& e) const { return rule_ != Reinsertion::Changed || e.redraws < redraws_; }

  // The edge's entry under `key` with the next ticket; any older one dies.
  void renew(EdgeState& edge, VertexId u, VertexId v, double key);
  void heapPush(const QueueEntry& e);
  void heapPop();
  // Drops dead entries once they are most of the heap: a dense run pushes
  // tens of millions of entries (every edge of each new vertex, re-keys), and
  // the heap would otherwise keep them all. Which live entry is first does not
  // change, so neither does the result.
  void compact();

  struct After {
    bool operator()(const QueueEntry& a, const QueueEntry& b) const { return b.before(a); }
  };
  std::vector<QueueEntry> heap_;  // a binary heap under After: the first entry on top
  detail::EdgeTable<EdgeState> edges_;
  std::vector<std::vector<VertexId>> parked_with_;  // vertex -> other ends of its parked edges
  std::unordered_map<VertexId, std::vector<std::uint64_t>> blocked_by_;  // changed rule: blocker -> edge keys
  std::uint64_t next_ticket_ = 0;
  Reinsertion rule_;
  unsigned redraws_;
};

}  // namespace rsec
