#pragma once
// Shortest paths over a roadmap's edge weights, as OMPL's PRM answers a
// query: A* with the space's distance to the goal as its heuristic. Edge
// weights are that distance, so it never overestimates what is left, and the
// lengths found are Dijkstra's.
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "rsec/core/graph/roadmap.h"

namespace rsec {

// Where a path starts or ends: a vertex and the cost of the motion joining it
// to the query's state (0 when the vertex is the end itself).
struct PathEnd {
  VertexId vertex;
  double cost;
};

// A shortest path: its length (the end costs included) and its vertices,
// from a source to a target.
struct FoundPath {
  double length = 0;
  std::vector<VertexId> vertices;
};

// G: Roadmap or JointRoadmap.
template <class G>
class BasicPathSearch {
 public:
  using State = typename G::State;

  // Keeps working memory for the roadmap's ids; g may gain edges between
  // searches (the greedy spanner grows it) but no vertices.
  explicit BasicPathSearch(const G& g);

  // The length of the shortest path from any source to any target, or
  // nothing when none is at most `limit`. `goal` is the state the targets
  // lead to: the heuristic is the distance to it, so each target's cost must
  // be at least its vertex's distance to `goal` (as a straight motion's is).
  std::optional<double> length(std::span<const PathEnd> from, std::span<const PathEnd> to, const State& goal,
                               double limit = std::numeric_limits<double>::infinity());
  // The same search, with the path's vertices.
  std::optional<FoundPath> path(std::span<const PathEnd> from, std::span<const PathEnd> to, const State& goal);
  // What a search may not use (a lazy planner's refusals): true for an edge
  // from -> to to be skipped.
  using EdgeFilter = std::function<bool(VertexId from, VertexId to)>;
  std::optional<FoundPath> path(std::span<const PathEnd> from, std::span<const PathEnd> to, const State& goal,
                                const EdgeFilter& skip);

 private:
  std::optional<double> search(std::span<const PathEnd> from, std::span<const PathEnd> to, const State& goal,
                               double limit, const EdgeFilter* skip = nullptr);
  void reset();
  double heuristic(VertexId x, const State& goal) const;
  void settle(VertexId x, double d);

  const G& g_;
  double margin_;  // see heuristic()
  std::vector<double> dist_, to_goal_;
  std::vector<VertexId> parent_;  // on the best path found so far to each vertex
  VertexId best_target_ = 0;      // the target the last search's best path ends at
  std::vector<VertexId> touched_;
};

using PathSearch = BasicPathSearch<Roadmap>;

}  // namespace rsec
