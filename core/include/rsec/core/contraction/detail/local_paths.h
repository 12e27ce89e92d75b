#pragma once
// Shortest paths around one proposed contraction, in the graph as it is and
// as it would be after contracting u and v to p, without changing the graph:
// what the relaxed contraction and the stretch guard compare (beyond the paper).
// Both are Dijkstra's searches over the edge weights that stop once every
// target is settled or the limit is passed, so they stay near the contraction.
#include <limits>
#include <span>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/graph/path_search.h"
#include "rsec/core/graph/roadmap.h"

namespace rsec {

inline constexpr double kUnreached = std::numeric_limits<double>::infinity();

// The graph after contracting u and v to p, where p joins `joined` (sorted,
// without u and v).
template <class G>
struct BasicContractedView {
  const G& g;
  VertexId u, v;
  const typename G::State& p;
  std::span<const VertexId> joined;
  // p's id in the view: no vertex of g has it.
  VertexId pId() const { return static_cast<VertexId>(g.idBound()); }
};

// Shortest-path lengths in g from `source` to each target; kUnreached for a
// target farther than `limit`.
std::vector<double> graphDistances(const RoadmapGraph& g, VertexId source, std::span<const VertexId> targets,
                                   double limit = kUnreached);
// From several sources at once, each starting at its cost.
std::vector<double> graphDistances(const RoadmapGraph& g, std::span<const PathEnd> sources, std::span<const VertexId> targets,
                                   double limit = kUnreached);

// Shortest-path lengths from `source` to each target before (in view.g) and
// after the contraction; kUnreached for a target farther than `limit`.
template <class G>
std::vector<double> distancesBefore(const BasicContractedView<G>& view, VertexId source, std::span<const VertexId> targets,
                                    double limit = kUnreached);
template <class G>
std::vector<double> distancesAfter(const BasicContractedView<G>& view, VertexId source, std::span<const VertexId> targets,
                                   double limit = kUnreached);

// The stretch guard's test: after the contraction, every two of p's
// neighbours a and b are joined by a path of at most t·|ab| (their distance
// in the space), or of at most what they had before when that was longer
// already. Sources run in parallel on the executor.
template <class G>
bool pathsStayShort(const BasicContractedView<G>& view, double t, const Executor& executor);

// Whether each vertex of `unjoined` (neighbours of u or v that p does not
// join) still reaches p within `stretch` times its distance to u or v before.
template <class G>
bool unjoinedStayClose(const BasicContractedView<G>& view, std::span<const VertexId> unjoined, double stretch);

using ContractedView = BasicContractedView<Roadmap>;

}  // namespace rsec
