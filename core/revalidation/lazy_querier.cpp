#include "rsec/core/revalidation/lazy_querier.h"

#include <algorithm>
#include <limits>

#include "rsec/core/graph/nearest.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

namespace {
enum VertexStatus : char { kUnknown, kValid, kRefused };
}  // namespace

template <class Sc>
BasicLazyQuerier<Sc>::BasicLazyQuerier(const Sc& scene, const Roadmap& g, unsigned k)
    : scene_(scene),
      g_(g),
      planner_(scene.space, *scene.world),
      search_(g),
      vertex_(g.idBound(), kUnknown),
      refused_([this](VertexId from, VertexId to) {
        return vertex_[to] == kRefused || (!refused_edges_.empty() && refused_edges_.contains(edgeKey(from, to)));
      }),
      k_(k ? k : prmStarK(g.vertexCount(), g.metric().dimension())) {
  states_.reserve(g.idBound());
  for (VertexId v = 0; v < g.idBound(); ++v) {
    states_.push_back(g.alive(v) ? g.state(v) : typename Roadmap::State());
    if (!g.alive(v)) vertex_[v] = kRefused;
  }
}

template <class Sc>
std::uint64_t BasicLazyQuerier<Sc>::edgeKey(VertexId u, VertexId v) const {
  return static_cast<std::uint64_t>(std::min(u, v)) * g_.idBound() + std::max(u, v);
}

template <class Sc>
bool BasicLazyQuerier<Sc>::vertexValid(VertexId v) {
  if (vertex_[v] == kUnknown) {
    ++figures_.vertices_checked;
    const bool valid = scene_.space.inBounds(states_[v]) && planner_.isValid(states_[v]);
    vertex_[v] = valid ? kValid : kRefused;
    figures_.vertices_refused += !valid;
  }
  return vertex_[v] == kValid;
}

template <class Sc>
bool BasicLazyQuerier<Sc>::edgeValid(VertexId u, VertexId v) {
  const std::uint64_t key = edgeKey(u, v);
  if (valid_edges_.contains(key)) return true;
  ++figures_.edges_checked;
  if (planner_.motionValid(states_[u], states_[v])) return valid_edges_.insert(key), true;
  ++figures_.edges_refused, refused_edges_.insert(key);
  return false;
}

// The k nearest valid vertices: the nearest checked, more of them as refusals leave fewer than k.
template <class Sc>
auto BasicLazyQuerier<Sc>::candidates(const State& q) -> End {
  End e{q, {}, {}, std::numeric_limits<double>::infinity()};
  for (std::size_t want = k_;; want *= 2) {
    const auto nearest = kNearest(g_.metric(), std::span<const State>(states_), q, static_cast<unsigned>(want));
    e.joins.clear();
    for (const auto& c : nearest) {
      if (e.joins.size() == k_) break;
      if (vertexValid(c.index)) e.joins.push_back({c.index, c.distance});
    }
    if (e.joins.size() == k_ || nearest.size() < want) break;
  }
  if (e.joins.size() == k_ && k_ > 0) e.kth_distance = e.joins.back().cost;
  e.checked.assign(e.joins.size(), 0);
  return e;
}

template <class Sc>
bool BasicLazyQuerier<Sc>::joinValid(End& e, VertexId v) {
  const auto it = std::ranges::find_if(e.joins, [&](const PathEnd& j) { return j.vertex == v; });
  auto& checked = e.checked[static_cast<std::size_t>(it - e.joins.begin())];
  if (checked) return true;
  ++figures_.joins_checked;
  if (planner_.motionValid(e.q, states_[v])) return checked = 1, true;
  ++figures_.joins_refused;
  e.checked.erase(e.checked.begin() + (it - e.joins.begin()));
  e.joins.erase(it);
  return false;
}

// Vertices first (a check each), then the motions in path order, up to the first that fails.
template <class Sc>
bool BasicLazyQuerier<Sc>::holds(const FoundPath& path, End& from, End& to) {
  bool vertices = true;
  for (VertexId v : path.vertices) vertices = vertexValid(v) && vertices;
  if (!vertices) return false;
  if (!joinValid(from, path.vertices.front())) return false;
  for (std::size_t i = 1; i < path.vertices.size(); ++i)
    if (!edgeValid(path.vertices[i - 1], path.vertices[i])) return false;
  return joinValid(to, path.vertices.back());
}

template <class Sc>
auto BasicLazyQuerier<Sc>::planStates(const Query& q) -> std::optional<std::vector<State>> {
  End from = candidates(q.start), to = candidates(q.goal);
  // og::PRM adds the start before the goal: the goal joins it when it is among the goal's k nearest.
  if (g_.distance(q.start, q.goal) < to.kth_distance && planner_.motionValid(q.start, q.goal))
    return std::vector<State>{q.start, q.goal};
  for (;;) {
    ++figures_.searches;
    const auto found = search_.path(from.joins, to.joins, q.goal, refused_);
    if (!found) return std::nullopt;
    if (!holds(*found, from, to)) continue;
    std::vector<State> out{q.start};
    for (VertexId v : found->vertices) out.push_back(states_[v]);
    out.push_back(q.goal);
    return out;
  }
}

template class BasicLazyQuerier<Scenario>;
template class BasicLazyQuerier<RobotScenario>;

}  // namespace rsec
