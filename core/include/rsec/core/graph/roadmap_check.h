#pragma once
// Independent re-validation of a roadmap: what every stage must leave true.
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/motion/local_planner.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

struct RoadmapCheckOptions {
  bool geometry = true;              // vertices valid, edges collision-free
  std::optional<double> drift_bound; // absolute; check every vertex against its ancestors
};

// The vertices and edges of a roadmap that break the scenario's geometry:
// vertices outside its bounds or in collision, and edges between valid
// vertices whose motion the local planner refuses. Found in parallel; each
// list in increasing order. With certificates (on a roadmap checked in
// another scene than its own, where they pay), the states a vertex's
// clearance certifies are skipped; the defects are the same.
struct RoadmapDefects {
  std::vector<VertexId> out_of_bounds, in_collision;
  std::vector<std::pair<VertexId, VertexId>> blocked_edges;  // (u, v), u < v
  CheckCounts checks;  // spent finding them
  bool empty() const { return out_of_bounds.empty() && in_collision.empty() && blocked_edges.empty(); }
};
// Sc: Scenario or RobotScenario, as below.
template <class Sc>
RoadmapDefects findDefects(const Sc& scenario, const typename Sc::Roadmap& g, const Executor& executor,
                           const CertificatePolicy& certificates = {}, const ProgressFn& progress = {});

// An original roadmap (each vertex its own ancestor, as an import makes)
// without its defects: the defective vertices with their edges, and the
// blocked edges. The vertices that stay are renumbered in order.
template <class G>
G withoutDefects(const G& g, const RoadmapDefects& defects);

// Problems found, one line each (empty: all good): self-loops, duplicate or
// one-sided edges, weights that differ from distances, ancestors that are not
// a partition of the originals, vertices out of bounds or invalid, blocked
// edges, drift.
template <class Sc>
std::vector<std::string> checkRoadmap(const Sc& scenario, const typename Sc::Roadmap& g, const Executor& executor,
                                      const RoadmapCheckOptions& options = {});

// Connected components (union-find over the edges).
std::size_t componentCount(const RoadmapGraph& g);
// The number of vertices in the largest of them (0 for an empty roadmap).
std::size_t largestComponentSize(const RoadmapGraph& g);
// The roadmap without every vertex outside its largest connected component
// (the first such, by representative, when several are as large).
template <class G>
G largestComponent(const G& g);

}  // namespace rsec
