#include "rsec/core/graph/path_search.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace rsec {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The metric without its rounding down, and how far below it a weight may
// fall per edge: SE3Space::rotationDistance reads angles below
// acos(1 - 1e-9) = 4.47e-5 as 0; a joint space's distance has no clamp.
double unclamped(const SE3Metric&, const State& s, const State& goal) {
  const double angle = std::acos(std::min(1.0, std::fabs(s.q.coeffs().dot(goal.q.coeffs()))));
  return (s.t - goal.t).norm() + angle;
}
constexpr double clampPerEdge(const SE3Metric&) { return 4.5e-5; }
double unclamped(const JointSpace& space, const JointState& s, const JointState& goal) {
  return space.distance(s, goal);
}
constexpr double clampPerEdge(const JointSpace&) { return 0.0; }

}  // namespace

template <class G>
BasicPathSearch<G>::BasicPathSearch(const G& g)
    : g_(g),
      margin_(clampPerEdge(g.metric()) * static_cast<double>(g.idBound() + 1)),
      dist_(g.idBound(), kInf),
      to_goal_(g.idBound(), kInf),
      parent_(g.idBound(), kNoVertex) {}

// A lower bound on any path's length from x to the goal: the true metric
// (for SE(3) with the unclamped angle) less the clamp's loss on at most
// |V| + 1 edges, and less a relative 1e-12 for rounding.
template <class G>
double BasicPathSearch<G>::heuristic(VertexId x, const State& goal) const {
  return std::max(0.0, unclamped(g_.metric(), g_.state(x), goal) * (1 - 1e-12) - margin_);
}

template <class G>
void BasicPathSearch<G>::settle(VertexId x, double d) {
  if (dist_[x] == kInf && to_goal_[x] == kInf) touched_.push_back(x);
  dist_[x] = d;
}

template <class G>
std::optional<double> BasicPathSearch<G>::length(std::span<const PathEnd> from, std::span<const PathEnd> to,
                                         const State& goal, double limit) {
  const auto best = search(from, to, goal, limit);
  reset();
  return best;
}

template <class G>
std::optional<FoundPath> BasicPathSearch<G>::path(std::span<const PathEnd> from, std::span<const PathEnd> to,
                                          const State& goal) {
  return path(from, to, goal, EdgeFilter());
}

template <class G>
std::optional<FoundPath> BasicPathSearch<G>::path(std::span<const PathEnd> from, std::span<const PathEnd> to,
                                                  const State& goal, const EdgeFilter& skip) {
  std::optional<FoundPath> out;
  if (const auto length = search(from, to, goal, kInf, skip ? &skip : nullptr)) {
    out.emplace().length = *length;
    for (VertexId x = best_target_; x != kNoVertex; x = parent_[x]) out->vertices.push_back(x);
    std::reverse(out->vertices.begin(), out->vertices.end());
  }
  reset();
  return out;
}

template <class G>
std::optional<double> BasicPathSearch<G>::search(std::span<const PathEnd> from, std::span<const PathEnd> to,
                                                 const State& goal, double limit, const EdgeFilter* skip) {
  for (const auto& t : to) {
    if (dist_[t.vertex] == kInf && to_goal_[t.vertex] == kInf) touched_.push_back(t.vertex);
    to_goal_[t.vertex] = std::min(to_goal_[t.vertex], t.cost);
  }
  using Item = std::tuple<double, double, VertexId>;  // f = g + h, g, vertex
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const auto& s : from) {
    if (s.cost >= dist_[s.vertex]) continue;
    settle(s.vertex, s.cost);
    parent_[s.vertex] = kNoVertex;
    open.push({s.cost + heuristic(s.vertex, goal), s.cost, s.vertex});
  }
  double best = kInf;
  while (!open.empty() && std::get<0>(open.top()) < best) {
    const auto [f, d, x] = open.top();
    open.pop();
    if (d > dist_[x]) continue;
    if (d + to_goal_[x] < best) best = d + to_goal_[x], best_target_ = x;
    for (const auto& n : g_.neighbors(x)) {
      const double nd = d + n.weight;
      if (nd >= dist_[n.id] || (skip && (*skip)(x, n.id))) continue;
      const double nf = nd + heuristic(n.id, goal);
      if (nf > limit) continue;  // every path through n is longer than the limit
      settle(n.id, nd);
      parent_[n.id] = x;
      open.push({nf, nd, n.id});
    }
  }
  if (best == kInf || best > limit) return std::nullopt;
  return best;
}

template <class G>
void BasicPathSearch<G>::reset() {
  for (VertexId x : touched_) dist_[x] = to_goal_[x] = kInf, parent_[x] = kNoVertex;
  touched_.clear();
}

template class BasicPathSearch<Roadmap>;
template class BasicPathSearch<JointRoadmap>;

}  // namespace rsec
