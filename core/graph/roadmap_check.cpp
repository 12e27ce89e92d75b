#include "rsec/core/graph/roadmap_check.h"

#include <cmath>
#include <algorithm>
#include <numeric>
#include <limits>
#include <optional>

#include "rsec/core/motion/local_planner.h"

namespace rsec {

namespace {

constexpr std::size_t kMaxReported = 20;

template <class G>
void structure(const G& g, std::vector<std::string>& problems) {
  std::vector<int> owner_count(g.originalCount(), 0);
  for (VertexId u : g.vertexIds()) {
    const auto adj = g.neighbors(u);
    for (std::size_t i = 0; i < adj.size(); ++i) {
      const auto& n = adj[i];
      const std::string edge = "edge (" + std::to_string(u) + ", " + std::to_string(n.id) + ")";
      if (n.id == u) problems.push_back(edge + ": self-loop");
      if (i > 0 && adj[i - 1].id >= n.id) problems.push_back(edge + ": duplicate or unsorted");
      if (!g.hasEdge(n.id, u)) problems.push_back(edge + ": missing its reverse");
      const double d = g.distance(g.state(u), g.state(n.id));
      if (!weightAgrees(n.weight, d))
        problems.push_back(edge + ": weight " + std::to_string(n.weight) + " differs from distance " + std::to_string(d));
    }
    for (VertexId a : g.ancestors(u)) {
      if (a < owner_count.size()) ++owner_count[a];
      else problems.push_back("vertex " + std::to_string(u) + ": ancestor out of range");
    }
  }
  for (std::size_t a = 0; a < owner_count.size(); ++a)
    if (owner_count[a] != 1)
      problems.push_back("original vertex " + std::to_string(a) + ": ancestor of " + std::to_string(owner_count[a]) +
                         " vertices (expected 1)");
}

// One verdict per vertex, computed in parallel, reported in id order.
void perVertex(const std::vector<VertexId>& ids, const Executor& ex, std::vector<std::string>& problems,
               const std::function<std::string(VertexId)>& verdict) {
  std::vector<std::string> found(ids.size());
  ex.forEach(ids.size(), [&](std::size_t i) { found[i] = verdict(ids[i]); });
  for (auto& f : found)
    if (!f.empty()) problems.push_back(std::move(f));
}

}  // namespace

template <class Sc>
RoadmapDefects findDefects(const Sc& scenario, const typename Sc::Roadmap& g, const Executor& executor,
                           const CertificatePolicy& certificates, const ProgressFn& progress) {
  enum Verdict : char { kValid, kOutOfBounds, kInCollision };
  const BasicLocalPlanner<Sc> planner(scenario.space, *scenario.world, certificates);
  std::vector<char> verdict(g.idBound(), kValid);
  std::vector<double> clearance(certificates.enabled ? g.idBound() : 0, 0.0);
  const auto ids = g.vertexIds();
  forEachReporting(executor, ids.size(), "checking vertices", progress, [&](std::size_t i) {
    const auto& s = g.state(ids[i]);
    verdict[ids[i]] = !scenario.space.inBounds(s) ? kOutOfBounds : !planner.isValid(s) ? kInCollision : kValid;
    if (!clearance.empty() && verdict[ids[i]] == kValid) clearance[ids[i]] = planner.clearance(s);
  });
  const auto clearanceOf = [&](VertexId v) { return clearance.empty() ? 0.0 : clearance[v]; };
  std::vector<std::vector<VertexId>> blocked(ids.size());
  forEachReporting(executor, ids.size(), "checking edges (by vertex)", progress, [&](std::size_t i) {
    const VertexId u = ids[i];
    if (verdict[u] != kValid) return;
    for (const auto& n : g.neighbors(u))
      if (u < n.id && verdict[n.id] == kValid &&
          !planner.motionValid(g.state(u), clearanceOf(u), g.state(n.id), clearanceOf(n.id)))
        blocked[i].push_back(n.id);
  });
  RoadmapDefects d;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (verdict[ids[i]] == kOutOfBounds) d.out_of_bounds.push_back(ids[i]);
    if (verdict[ids[i]] == kInCollision) d.in_collision.push_back(ids[i]);
    for (VertexId v : blocked[i]) d.blocked_edges.emplace_back(ids[i], v);
  }
  d.checks = planner.counts();
  return d;
}

template <class G>
G withoutDefects(const G& g, const RoadmapDefects& defects) {
  std::vector<VertexId> renumbered(g.idBound(), kNoVertex);
  std::vector<bool> drop(g.idBound(), false);
  for (const auto* list : {&defects.out_of_bounds, &defects.in_collision})
    for (VertexId v : *list) drop[v] = true;
  G out(g.metric());
  for (VertexId v : g.vertexIds())
    if (!drop[v]) renumbered[v] = out.addVertex(g.state(v));
  g.forEachEdge([&](VertexId u, VertexId v, double) {
    if (renumbered[u] != kNoVertex && renumbered[v] != kNoVertex &&
        !std::ranges::binary_search(defects.blocked_edges, std::pair(u, v)))
      out.addEdge(renumbered[u], renumbered[v]);
  });
  return out;
}

template <class Sc>
std::vector<std::string> checkRoadmap(const Sc& scenario, const typename Sc::Roadmap& g, const Executor& executor,
                                      const RoadmapCheckOptions& options) {
  std::vector<std::string> problems;
  structure(g, problems);
  const auto ids = g.vertexIds();
  if (options.geometry) {
    const RoadmapDefects d = findDefects(scenario, g, executor);
    for (VertexId v : d.out_of_bounds) problems.push_back("vertex " + std::to_string(v) + ": outside the scenario's bounds");
    for (VertexId v : d.in_collision) problems.push_back("vertex " + std::to_string(v) + ": invalid state");
    for (const auto& [u, v] : d.blocked_edges)
      problems.push_back("edge (" + std::to_string(u) + ", " + std::to_string(v) + "): motion in collision");
  }
  if (options.drift_bound) {
    perVertex(ids, executor, problems, [&](VertexId v) -> std::string {
      for (VertexId a : g.ancestors(v))
        if (!(g.distance(g.originalState(a), g.state(v)) <= *options.drift_bound))  // NaN fails
          return "vertex " + std::to_string(v) + ": drifted beyond the bound from ancestor " + std::to_string(a);
      return {};
    });
  }
  if (problems.size() > kMaxReported) {
    const std::size_t more = problems.size() - kMaxReported;
    problems.resize(kMaxReported);
    problems.push_back("... and " + std::to_string(more) + " more");
  }
  return problems;
}

namespace {

// Each live vertex's component representative (union-find over the edges).
std::vector<VertexId> componentRoots(const RoadmapGraph& g) {
  std::vector<VertexId> parent(g.idBound());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](VertexId x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  g.forEachEdge([&](VertexId u, VertexId v, double) { parent[find(u)] = find(v); });
  for (VertexId x = 0; x < parent.size(); ++x) parent[x] = find(x);
  return parent;
}

// Each representative's component size (indexed by vertex id).
std::vector<std::size_t> componentSizes(const RoadmapGraph& g, const std::vector<VertexId>& roots) {
  std::vector<std::size_t> size(g.idBound(), 0);
  for (VertexId v : g.vertexIds()) ++size[roots[v]];
  return size;
}

}  // namespace

std::size_t componentCount(const RoadmapGraph& g) {
  const auto roots = componentRoots(g);
  std::size_t components = 0;
  for (VertexId v : g.vertexIds()) components += roots[v] == v;
  return components;
}

std::size_t largestComponentSize(const RoadmapGraph& g) {
  const auto size = componentSizes(g, componentRoots(g));
  return size.empty() ? 0 : *std::max_element(size.begin(), size.end());
}

template <class G>
G largestComponent(const G& g) {
  const auto roots = componentRoots(g);
  const auto size = componentSizes(g, roots);
  const auto largest = static_cast<VertexId>(std::max_element(size.begin(), size.end()) - size.begin());
  G out = g;
  for (VertexId v : g.vertexIds())
    if (roots[v] != largest) out.removeVertex(v);
  return out;
}

#define RSEC_ROADMAP_CHECK(Sc)                                                                                   \
  template RoadmapDefects findDefects(const Sc&, const Sc::Roadmap&, const Executor&, const CertificatePolicy&,  \
                                      const ProgressFn&);                                                        \
  template Sc::Roadmap withoutDefects(const Sc::Roadmap&, const RoadmapDefects&);                              \
  template std::vector<std::string> checkRoadmap(const Sc&, const Sc::Roadmap&, const Executor&,               \
                                                 const RoadmapCheckOptions&);                                  \
  template Sc::Roadmap largestComponent(const Sc::Roadmap&);
RSEC_ROADMAP_CHECK(Scenario)
RSEC_ROADMAP_CHECK(RobotScenario)
#undef RSEC_ROADMAP_CHECK

}  // namespace rsec
