#include "rsec/core/revalidation/revalidation.h"

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

namespace {

// An original the repair brings back: its number and the lost vertex that held it.
struct Restored {
  VertexId original, lost;
};

// The valid originals of the lost vertices, in order of vertex, then original.
template <class Sc>
std::vector<Restored> restorable(const Sc& scene, const typename Sc::Roadmap& g, const std::vector<VertexId>& lost,
                                 const BasicLocalPlanner<Sc>& planner, const Executor& executor) {
  std::vector<std::vector<Restored>> found(lost.size());
  executor.forEach(lost.size(), [&](std::size_t i) {
    for (VertexId a : g.ancestors(lost[i]))
      if (const auto& s = g.originalState(a); scene.space.inBounds(s) && planner.isValid(s)) found[i].push_back({a, lost[i]});
  });
  std::vector<Restored> out;
  for (auto& f : found) out.insert(out.end(), f.begin(), f.end());
  return out;
}

// Where each restored original may join: the kept neighbours of the vertex
// that held it (by id in `g`) and the restored originals (by index in
// `restored`) of that vertex and of its lost neighbours; each pair once.
template <class G>
std::vector<std::pair<std::size_t, VertexId>> candidateJoins(const G& g, const std::vector<Restored>& restored,
                                                             const std::vector<char>& is_lost,
                                                             std::vector<std::pair<std::size_t, std::size_t>>& among) {
  std::map<VertexId, std::vector<std::size_t>> by_lost;
  for (std::size_t i = 0; i < restored.size(); ++i) by_lost[restored[i].lost].push_back(i);
  std::vector<std::pair<std::size_t, VertexId>> to_kept;
  for (std::size_t i = 0; i < restored.size(); ++i) {
    const VertexId v = restored[i].lost;
    for (const auto& n : g.neighbors(v)) {
      if (!is_lost[n.id]) {
        to_kept.emplace_back(i, n.id);
      } else if (const auto it = by_lost.find(n.id); it != by_lost.end() && v < n.id) {
        for (std::size_t j : it->second) among.emplace_back(i, j);
      }
    }
    for (std::size_t j : by_lost[v])
      if (i < j) among.emplace_back(i, j);
  }
  return to_kept;
}

// `g` with only the originals some vertex holds, renumbered in order.
template <class G>
G withHeldOriginals(const G& g) {
  std::vector<VertexId> renumber(g.originalCount(), kNoVertex);
  for (VertexId v : g.vertexIds())
    for (VertexId a : g.ancestors(v)) renumber[a] = 0;
  std::vector<typename G::State> originals;
  for (VertexId a = 0; a < renumber.size(); ++a)
    if (renumber[a] != kNoVertex) renumber[a] = static_cast<VertexId>(originals.size()), originals.push_back(g.originalState(a));
  G out(g.metric());
  std::vector<VertexId> id(g.idBound(), kNoVertex);
  for (VertexId v : g.vertexIds()) {
    std::vector<VertexId> ancestors;
    for (VertexId a : g.ancestors(v)) ancestors.push_back(renumber[a]);
    std::ranges::sort(ancestors);
    id[v] = out.addVertex(g.state(v), std::move(ancestors));
  }
  g.forEachEdge([&](VertexId u, VertexId v, double w) { out.addEdge(id[u], id[v], w); });
  out.setOriginals(std::move(originals));
  return out;
}

double share(std::size_t part, std::size_t whole) {
  return whole ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

}  // namespace

template <class Sc>
BasicRevalidated<typename Sc::Roadmap> revalidate(const Sc& scene, const typename Sc::Roadmap& g,
                                                  const Executor& executor, const RevalidationSettings& settings,
                                                  const ProgressFn& progress) {
  const RoadmapDefects d = findDefects(scene, g, executor, settings.certificates, progress);
  RevalidationFigures f;
  f.vertices = g.vertexCount(), f.edges = g.edgeCount();
  f.components_before = componentCount(g), f.largest_component_before = share(largestComponentSize(g), g.vertexCount());
  f.checks = d.checks;

  std::vector<VertexId> lost = d.out_of_bounds;
  lost.insert(lost.end(), d.in_collision.begin(), d.in_collision.end());
  std::ranges::sort(lost);
  std::vector<char> is_lost(g.idBound(), 0);
  for (VertexId v : lost) is_lost[v] = 1;

  const BasicLocalPlanner<Sc> planner(scene.space, *scene.world);
  std::vector<Restored> restored;
  if (settings.repair) restored = restorable(scene, g, lost, planner, executor);
  std::vector<std::pair<std::size_t, std::size_t>> among;
  const auto to_kept = candidateJoins(g, restored, is_lost, among);

  typename Sc::Roadmap work = g;
  for (const auto& [u, v] : d.blocked_edges) work.removeEdge(u, v);
  for (VertexId v : lost) work.removeVertex(v);
  f.lost_vertices = lost.size(), f.blocked_edges = d.blocked_edges.size();
  f.lost_edges = g.edgeCount() - work.edgeCount();

  std::vector<VertexId> id(restored.size());
  for (std::size_t i = 0; i < restored.size(); ++i)
    id[i] = work.addVertex(g.originalState(restored[i].original), {restored[i].original});
  // Each candidate motion checked in parallel, the valid ones joined in order.
  std::vector<std::pair<VertexId, VertexId>> joins;
  for (const auto& [i, v] : to_kept) joins.emplace_back(id[i], v);
  for (const auto& [i, j] : among) joins.emplace_back(id[i], id[j]);
  std::vector<char> valid(joins.size(), 0);
  executor.forEach(joins.size(), [&](std::size_t e) {
    valid[e] = planner.motionValid(work.state(joins[e].first), work.state(joins[e].second));
  });
  for (std::size_t e = 0; e < joins.size(); ++e)
    if (valid[e]) f.restored_edges += work.addEdge(joins[e].first, joins[e].second);
  f.restored_vertices = restored.size();
  f.checks.collision += planner.counts().collision;

  BasicRevalidated<typename Sc::Roadmap> out{withHeldOriginals(work).compacted(), f};
  auto& o = out.figures;
  o.lost_originals = g.originalCount() - out.roadmap.originalCount();
  o.components_after = componentCount(out.roadmap);
  o.largest_component_after = share(largestComponentSize(out.roadmap), out.roadmap.vertexCount());
  return out;
}

template BasicRevalidated<Scenario::Roadmap> revalidate(const Scenario&, const Scenario::Roadmap&, const Executor&,
                                                        const RevalidationSettings&, const ProgressFn&);
template BasicRevalidated<RobotScenario::Roadmap> revalidate(const RobotScenario&, const RobotScenario::Roadmap&,
                                                             const Executor&, const RevalidationSettings&,
                                                             const ProgressFn&);

}  // namespace rsec
