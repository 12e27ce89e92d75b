#include "rsec/core/roadmap_check.h"

#include <cmath>
#include <algorithm>
#include <numeric>
#include <optional>

#include "rsec/core/local_planner.h"

namespace rsec {

namespace {

constexpr std::size_t kMaxReported = 20;

void structure(const Roadmap& g, std::vector<std::string>& problems) {
  std::vector<int> owner_count(g.originalCount(), 0);
  for (VertexId u : g.vertexIds()) {
    const auto adj = g.neighbors(u);
    for (std::size_t i = 0; i < adj.size(); ++i) {
      const auto& n = adj[i];
      const std::string edge = "edge (" + std::to_string(u) + ", " + std::to_string(n.id) + ")";
      if (n.id == u) problems.push_back(edge + ": self-loop");
      if (i > 0 && adj[i - 1].id >= n.id) problems.push_back(edge + ": duplicate or unsorted");
      if (!g.hasEdge(n.id, u)) problems.push_back(edge + ": missing its reverse");
      const double d = SE3Space::distance(g.state(u), g.state(n.id));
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

std::vector<std::string> checkRoadmap(const Scenario& scenario, const Roadmap& g, const Executor& executor,
                                      const RoadmapCheckOptions& options) {
  std::vector<std::string> problems;
  structure(g, problems);
  const auto ids = g.vertexIds();
  if (options.geometry) {
    const LocalPlanner planner(scenario.space, *scenario.world);
    perVertex(ids, executor, problems, [&](VertexId v) -> std::string {
      if (!scenario.world->isValid(g.state(v))) return "vertex " + std::to_string(v) + ": invalid state";
      for (const auto& n : g.neighbors(v))
        if (v < n.id && !planner.motionValid(g.state(v), g.state(n.id)))
          return "edge (" + std::to_string(v) + ", " + std::to_string(n.id) + "): motion in collision";
      return {};
    });
  }
  if (options.drift_bound) {
    perVertex(ids, executor, problems, [&](VertexId v) -> std::string {
      for (VertexId a : g.ancestors(v))
        if (!(SE3Space::distance(g.originalState(a), g.state(v)) <= *options.drift_bound))  // NaN fails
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
std::vector<VertexId> componentRoots(const Roadmap& g) {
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

}  // namespace

std::size_t componentCount(const Roadmap& g) {
  const auto roots = componentRoots(g);
  std::size_t components = 0;
  for (VertexId v : g.vertexIds()) components += roots[v] == v;
  return components;
}

Roadmap largestComponent(const Roadmap& g) {
  const auto roots = componentRoots(g);
  std::vector<std::size_t> size(g.idBound(), 0);
  for (VertexId v : g.vertexIds()) ++size[roots[v]];
  const auto largest = static_cast<VertexId>(std::max_element(size.begin(), size.end()) - size.begin());
  Roadmap out = g;
  for (VertexId v : g.vertexIds())
    if (roots[v] != largest) out.removeVertex(v);
  return out;
}

}  // namespace rsec
