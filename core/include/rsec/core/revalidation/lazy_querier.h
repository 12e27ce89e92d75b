#pragma once
// Queries in a scene the roadmap was not checked in, answered as LazyPRM
// answers them (Bohlin and Kavraki, ICRA 2000): search as if every stored
// vertex and edge were valid, check only what the path found uses, drop what
// fails and search again, until the path holds or none is left. What a check
// learns is kept for the next query in the same scene.
//
// The answer is the one BasicRoadmapQuerier::planStates gives on the
// revalidated roadmap (revalidate) with the same k: the shortest path over
// the valid vertices and edges, with the same joins. That needs the ends'
// candidates to be the k nearest *valid* vertices, so the vertices nearest an
// end are checked until k are valid (a vertex is one check); the joining
// motions and the roadmap's own edges are checked lazily. A path that holds
// is the shortest there is: every shorter one used something that failed.
#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/graph/path_search.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/motion/local_planner.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

// What the checks found so far.
struct LazyFigures {
  std::size_t vertices_checked = 0, vertices_refused = 0;
  std::size_t edges_checked = 0, edges_refused = 0;  // the roadmap's own
  std::size_t joins_checked = 0, joins_refused = 0;  // the query ends' motions
  std::size_t searches = 0;
};

template <class Sc>
class BasicLazyQuerier {
 public:
  using State = typename Sc::State;
  using Roadmap = typename Sc::Roadmap;
  using Query = BasicQuery<State>;

  // Reads the roadmap in place: what fails is skipped, not removed, so a
  // querier per scene costs no copy. `k`: the nearest valid vertices an end
  // may join (0: prmStarK of the roadmap, which is what a roadmap
  // revalidated from it records for its own queries).
  BasicLazyQuerier(const Sc& scene, const Roadmap& g, unsigned k = 0);
  BasicLazyQuerier(const Sc&, Roadmap&&, unsigned = 0) = delete;  // the roadmap must outlive it

  // The path og::PRM returns from the revalidated roadmap (see
  // BasicRoadmapQuerier::planStates): start, vertices, goal; or nothing.
  // The ends must be valid in the scene. Not thread-safe: it learns.
  std::optional<std::vector<State>> planStates(const Query& q);

  unsigned k() const { return k_; }
  const LazyFigures& figures() const { return figures_; }
  CheckCounts counts() const { return planner_.counts(); }

 private:
  struct End {
    State q;
    std::vector<PathEnd> joins;  // the k nearest valid vertices, less the refused motions
    std::vector<char> checked;   // per join: its motion checked and valid
    double kth_distance = 0;     // of the k-th nearest valid vertex (infinite with fewer)
  };
  End candidates(const State& q);
  bool vertexValid(VertexId v);
  bool edgeValid(VertexId u, VertexId v);
  bool joinValid(End& e, VertexId v);
  // The path's first failure dropped from the roadmap or from an end; true when all of it holds.
  bool holds(const FoundPath& path, End& from, End& to);

  std::uint64_t edgeKey(VertexId u, VertexId v) const;

  const Sc& scene_;
  const Roadmap& g_;
  BasicLocalPlanner<Sc> planner_;
  BasicPathSearch<Roadmap> search_;
  std::vector<typename Roadmap::State> states_;  // by id, for the nearest vertices
  std::vector<char> vertex_;                     // by id: 0 unknown, 1 valid, 2 refused (or no vertex)
  std::unordered_set<std::uint64_t> valid_edges_, refused_edges_;
  typename BasicPathSearch<Roadmap>::EdgeFilter refused_;  // what the searches skip
  unsigned k_;
  LazyFigures figures_;
};

using LazyQuerier = BasicLazyQuerier<Scenario>;
using LazyJointQuerier = BasicLazyQuerier<RobotScenario>;

}  // namespace rsec
