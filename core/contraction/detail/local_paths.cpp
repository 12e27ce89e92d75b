#include "rsec/core/contraction/detail/local_paths.h"

#include <algorithm>
#include <queue>
#include <utility>

namespace rsec {

namespace {

// Dijkstra from `source` until every target is settled or nothing within
// `limit` is left; each(x, f) calls f(neighbour, weight) for x's edges. The
// working memory is per thread, so contractionStretch's sources can run side
// by side, and is reset through the vertices touched.
template <class EachNeighbor>
std::vector<double> boundedDijkstra(std::size_t id_bound, std::span<const PathEnd> sources,
                                    std::span<const VertexId> targets, double limit, const EachNeighbor& each) {
  thread_local std::vector<double> dist;
  thread_local std::vector<char> is_target;
  thread_local std::vector<VertexId> touched;
  if (dist.size() < id_bound) dist.resize(id_bound, kUnreached), is_target.resize(id_bound, 0);
  std::size_t remaining = 0;
  for (VertexId t : targets) remaining += is_target[t] ? 0 : (is_target[t] = 1);
  using Item = std::pair<double, VertexId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const auto& [source, cost] : sources) {
    if (cost > limit || cost >= dist[source]) continue;
    if (dist[source] == kUnreached) touched.push_back(source);
    dist[source] = cost;
    open.push({cost, source});
  }
  while (!open.empty() && remaining > 0) {
    const double d = open.top().first;  // not a structured binding: clang 14 cannot capture one in a lambda
    const VertexId x = open.top().second;
    open.pop();
    if (d > dist[x]) continue;
    if (is_target[x] == 1) is_target[x] = 2, --remaining;  // settled
    each(x, [&](VertexId y, double w) {
      const double nd = d + w;
      if (nd > limit || nd >= dist[y]) return;
      if (dist[y] == kUnreached) touched.push_back(y);
      dist[y] = nd;
      open.push({nd, y});
    });
  }
  std::vector<double> out;
  out.reserve(targets.size());
  for (VertexId t : targets) out.push_back(is_target[t] == 2 ? dist[t] : kUnreached);
  for (VertexId x : touched) dist[x] = kUnreached;
  for (VertexId t : targets) is_target[t] = 0;
  touched.clear();
  return out;
}

}  // namespace

std::vector<double> graphDistances(const RoadmapGraph& g, std::span<const PathEnd> sources, std::span<const VertexId> targets,
                                   double limit) {
  return boundedDijkstra(g.idBound(), sources, targets, limit, [&](VertexId x, const auto& f) {
    for (const auto& n : g.neighbors(x)) f(n.id, n.weight);
  });
}

std::vector<double> graphDistances(const RoadmapGraph& g, VertexId source, std::span<const VertexId> targets, double limit) {
  const PathEnd from[] = {{source, 0.0}};
  return graphDistances(g, from, targets, limit);
}

template <class G>
std::vector<double> distancesBefore(const BasicContractedView<G>& view, VertexId source, std::span<const VertexId> targets,
                                    double limit) {
  return graphDistances(view.g, source, targets, limit);
}

template <class G>
std::vector<double> distancesAfter(const BasicContractedView<G>& view, VertexId source, std::span<const VertexId> targets,
                                   double limit) {
  const VertexId p = view.pId();
  const PathEnd from[] = {{source, 0.0}};
  return boundedDijkstra(view.g.idBound() + 1, from, targets, limit, [&](VertexId x, const auto& f) {
    if (x == p) {
      for (VertexId w : view.joined) f(w, view.g.distance(view.p, view.g.state(w)));
      return;
    }
    for (const auto& n : view.g.neighbors(x))
      if (n.id != view.u && n.id != view.v) f(n.id, n.weight);
    if (std::ranges::binary_search(view.joined, x)) f(p, view.g.distance(view.p, view.g.state(x)));
  });
}

namespace {
// Sums of the same edges in another order may differ in the last bits.
bool noLonger(double after, double before) { return after <= before * (1 + 1e-12) + 1e-12; }
}  // namespace

template <class G>
bool pathsStayShort(const BasicContractedView<G>& view, double t, const Executor& executor) {
  const auto nb = view.joined;
  return executor.allOf(nb.size(), [&](std::size_t i, const std::atomic<bool>&) {
    const VertexId a = nb[i];
    const double ap = view.g.distance(view.p, view.g.state(a));
    // Settled without a search: an edge between the two survives (and no
    // path is shorter than it), or the way through p is short enough.
    std::vector<VertexId> pending;
    std::vector<double> bound;
    for (std::size_t j = i + 1; j < nb.size(); ++j) {
      const VertexId b = nb[j];
      const double limit = t * view.g.distance(view.g.state(a), view.g.state(b));
      if (view.g.hasEdge(a, b) || ap + view.g.distance(view.p, view.g.state(b)) <= limit) continue;
      pending.push_back(b), bound.push_back(limit);
    }
    if (pending.empty()) return true;
    const auto after = distancesAfter(view, a, pending, *std::ranges::max_element(bound));
    std::vector<VertexId> longer;  // beyond t·|ab|: only as long as before will do
    for (std::size_t k = 0; k < pending.size(); ++k)
      if (!(after[k] <= bound[k])) longer.push_back(pending[k]);
    if (longer.empty()) return true;
    const auto before = distancesBefore(view, a, longer);
    const auto again = distancesAfter(view, a, longer, *std::ranges::max_element(before) * (1 + 1e-12) + 1e-12);
    for (std::size_t k = 0; k < longer.size(); ++k)
      if (!noLonger(again[k], before[k])) return false;
    return true;
  });
}

template <class G>
bool unjoinedStayClose(const BasicContractedView<G>& view, std::span<const VertexId> unjoined, double stretch) {
  const VertexId ends[] = {view.u, view.v}, p[] = {view.pId()};
  for (VertexId w : unjoined) {
    const auto before = distancesBefore(view, w, ends);
    const double limit = stretch * std::min(before[0], before[1]);
    if (!(distancesAfter(view, w, p, limit)[0] <= limit)) return false;
  }
  return true;
}

#define RSEC_LOCAL_PATHS(G)                                                                                   \
  template std::vector<double> distancesBefore(const BasicContractedView<G>&, VertexId, std::span<const VertexId>,  \
                                               double);                                                          \
  template std::vector<double> distancesAfter(const BasicContractedView<G>&, VertexId, std::span<const VertexId>,   \
                                              double);                                                           \
  template bool pathsStayShort(const BasicContractedView<G>&, double, const Executor&);                         \
  template bool unjoinedStayClose(const BasicContractedView<G>&, std::span<const VertexId>, double);
RSEC_LOCAL_PATHS(Roadmap)
RSEC_LOCAL_PATHS(JointRoadmap)
#undef RSEC_LOCAL_PATHS

}  // namespace rsec
