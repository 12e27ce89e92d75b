#pragma once
// Roadmap quality as the paper measures it (Section IV), with queries
// answered the way OMPL's PRM answers them: a query state becomes a temporary
// vertex joined to each of its k nearest roadmap vertices whose straight
// motion is valid (k = prmStarK(|V|) of that roadmap, the same rule for every
// roadmap), and A* over edge weights (PathSearch) finds the shortest path;
// its length includes both connection segments. The joining motions are
// checked lazily (as LazyPRM checks edges): the search first assumes them
// all valid and checks only those its path uses; a refused one sends that end
// to check all of its own. The answers are those of checking every motion
// first, since only a checked path is returned and a shorter one, if any,
// used a refused motion.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/motion/local_planner.h"
#include "rsec/core/graph/path_search.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

template <class State>
struct BasicQuery {
  State start, goal;
};
using Query = BasicQuery<State>;

// Sc is Scenario or RobotScenario below.
template <class Sc>
using QueriesOf = std::vector<BasicQuery<typename Sc::State>>;

// How a query's length is counted (the paper says only "the average
// shortest path length ... for random queries"):
//   joined: random valid states, joined as OMPL's PRM joins them, the joins
//           counted (what a user who plans with the roadmap gets);
//   graph: the same queries, counted inside the graph only, from the path's
//          first roadmap vertex to its last;
//   vertices: pairs of random original vertices, each answered from the
//             vertex it was contracted into, counted inside the graph.
enum class QueryProtocol { Joined, Graph, Vertices };
std::string toString(QueryProtocol p);
QueryProtocol parseQueryProtocol(const std::string& name);  // SettingsError listing the names
std::vector<std::string> queryProtocolNames();

// Pairs of original vertex ids, the same for every roadmap descending from
// one original of `originals` vertices.
struct VertexPairs {
  std::size_t originals = 0;
  std::vector<std::pair<VertexId, VertexId>> pairs;
};
VertexPairs drawVertexPairs(std::size_t originals, std::size_t n, std::uint64_t seed);

// Valid query pairs and valid samples from seeded per-index streams: the same
// for every roadmap of a scenario.
template <class Sc>
QueriesOf<Sc> drawQueries(const Sc& s, std::size_t n, std::uint64_t seed);
// Query pairs from a stream of their own: a roadmap may be built on them
// (the stretch repair's training queries) while the evaluation, drawn with
// drawQueries from the same seed, stays independent of them.
template <class Sc>
QueriesOf<Sc> drawTrainingQueries(const Sc& s, std::size_t n, std::uint64_t seed);
template <class Sc>
std::vector<typename Sc::State> drawConnectivitySamples(const Sc& s, std::size_t n, std::uint64_t seed);

template <class Sc>
class BasicRoadmapQuerier {
 public:
  using State = typename Sc::State;
  using Roadmap = typename Sc::Roadmap;
  using Query = BasicQuery<State>;

  // With certificates, every vertex's clearance is computed up front (by the
  // executor) and each query state's once per connect.
  // `k`: the nearest vertices a query state may join (0: prmStarK(|V|), OMPL's rule).
  BasicRoadmapQuerier(const Sc& scenario, const Roadmap& g, const Executor& executor,
                      CertificateMode certificates = CertificateMode::Auto, unsigned k = 0);
  BasicRoadmapQuerier(const Sc&, Roadmap&&, const Executor&, CertificateMode = {},
                      unsigned = 0) = delete;  // the roadmap must outlive it

  using Connection = PathEnd;
  // Every valid joining motion of q (checked eagerly).
  std::vector<Connection> connect(const State& q) const;
  // Whether any joining motion of q is valid: the nearest first, up to the first valid one.
  bool connects(const State& q) const;
  // A shortest path (its length and roadmap vertices), or nothing when the query is not answered.
  std::optional<FoundPath> shortestRoute(const Query& q) const;
  // Its states: the start, its vertices', the goal.
  std::vector<State> statesOf(const Query& q, const FoundPath& path) const;
  // Shortest path length, or nothing when the query is not answered.
  std::optional<double> shortestPath(const Query& q) const;
  // The states of a shortest path, start and goal included, or nothing.
  std::optional<std::vector<State>> pathStates(const Query& q) const;
  // The path og::PRM returns from this roadmap: as pathStates, except that
  // the goal may also join the start (PRM adds the start to its roadmap
  // before the goal): when the start is among the goal's k nearest and the
  // straight motion is valid, the path is that motion. pathStates is the
  // paper's protocol, which joins both ends to the roadmap only.
  std::optional<std::vector<State>> planStates(const Query& q) const;
  CheckCounts counts() const { return planner_.counts(); }

 private:
  struct End;  // a query state and its candidate vertices, checked or not
  End candidates(const State& q) const;
  // Whether the goal joins the start directly, as above.
  bool joinsDirectly(const End& start, const End& goal) const;
  std::optional<FoundPath> route(const Query& q, bool direct) const;
  bool motionValid(const End& e, std::size_t candidate) const;
  struct QueryCost {
    double search_seconds = 0, motion_seconds = 0;
  };
  // Whether the motion to v (a candidate of e) is valid. A refusal drops v,
  // or (once the query's searches cost more than its motions) checks all of
  // e's candidates and drops the invalid ones.
  bool confirm(End& e, VertexId v, QueryCost& cost) const;

  const Roadmap& g_;
  BasicLocalPlanner<Sc> planner_;
  std::vector<State> states_;    // of the vertices, dense
  std::vector<VertexId> ids_;    // dense index -> vertex id
  std::vector<double> clearance_;  // dense, with certificates
  unsigned k_;
};

using RoadmapQuerier = BasicRoadmapQuerier<Scenario>;

// What a user does to a roadmap's path before using it (rsec evaluate
// --simplify: OMPL's PathSimplifier), given the path and the query's index.
template <class State>
using BasicPathRefiner = std::function<std::vector<State>(const std::vector<State>& path, std::size_t query)>;
using PathRefiner = BasicPathRefiner<State>;

// The length of a path (start to goal) under the metric; the rigid body's.
template <class Metric>
double pathLength(const Metric& metric, const std::vector<typename Metric::State>& path);
inline double pathLength(const std::vector<State>& path) { return pathLength(SE3Metric(), path); }

struct RoadmapEvaluation {
  std::vector<std::optional<double>> lengths;  // per query, joined (QueryProtocol::Joined)
  std::vector<std::optional<double>> graph_lengths;  // per query, inside the graph (Graph)
  std::vector<std::optional<double>> pair_lengths;   // per vertex pair (Vertices), when pairs were given
  std::vector<std::optional<double>> refined_lengths;  // per query, when evaluated with a PathRefiner
  std::vector<std::optional<double>> joined_alike_lengths;  // per query, of a sparse roadmap: joinedAlikeLengths
  double answered_share = 0;
  double connectivity = 0;       // share of samples that connect
  double mean_query_seconds = 0;
  std::size_t vertices = 0, edges = 0;
  double size = 0;               // dof·|V| + 3·|E|
  CheckCounts checks;            // spent connecting queries and samples
};

// `pairs`: the vertex pairs of the Vertices protocol; a roadmap with
// another number of originals (SPARS2's own) answers none of them.
template <class Sc>
RoadmapEvaluation evaluateRoadmap(const Sc& s, const typename Sc::Roadmap& g, const QueriesOf<Sc>& queries,
                                  const std::vector<typename Sc::State>& samples, const Executor& executor,
                                  CertificateMode certificates = CertificateMode::Auto,
                                  const BasicPathRefiner<typename Sc::State>& refine = {}, unsigned query_k = 0,
                                  const VertexPairs& pairs = {});

// Where a sparse path's excess lies: for each query the sparse roadmap
// answers, the length of the path that joins where the sparse path joins
// (its two joining motions) and crosses between its first and last vertex
// as the original roadmap does (the original's answer between those two
// states). The sparse path exceeds it by its crossing's stretch, which a
// bound on vertex pairs bounds; the rest of its excess over the original's
// path is in where it joins.
template <class Sc>
std::vector<std::optional<double>> joinedAlikeLengths(const Sc& s, const typename Sc::Roadmap& original,
                                                      const typename Sc::Roadmap& sparse, const QueriesOf<Sc>& queries,
                                                      const Executor& executor,
                                                      CertificateMode certificates = CertificateMode::Auto,
                                                      unsigned query_k = 0);

// One query both roadmaps answer: its index in the query list, both lengths
// and, where measured, the sparse path's joined-alike length.
struct QueryStretch {
  std::size_t query = 0;
  double original = 0, sparse = 0;
  std::optional<double> joined_alike = {};
  double ratio() const { return sparse / original; }
};

struct Comparison {
  double path_degradation = 0;  // mean length sparse / mean length original, over queries both answer
  double mean_query_ratio = 0;  // mean of per-query ratios
  double p95_query_ratio = 0;   // the 95th percentile of per-query ratios (nearest rank)
  double worst_query_ratio = 0;
  double worst_long_query_ratio = 0;  // the worst among queries whose original length is at least the median
  double worst_query_share = 0;  // the worst query's original length / the mean original length (short queries stretch most)
  // Of the sparse paths' summed excess over the original's, the share that
  // joining alike already costs: sum(joined alike - original) / sum(sparse -
  // original) over the queries with a joined-alike length, when that excess is positive.
  std::optional<double> join_excess_share;
  std::size_t common_answered = 0;
  double compression = 0;       // size(original) / size(sparse)
  double vertex_share = 0;      // |V'| / |V|
  double edge_share = 0;        // |E'| / |E|
  std::vector<QueryStretch> queries;  // the queries both answer, in query order
};

// The queries both answer under the protocol; joined-alike lengths are of the joined protocol only.
Comparison compare(const RoadmapEvaluation& original, const RoadmapEvaluation& sparse,
                   QueryProtocol protocol = QueryProtocol::Joined);
// The same over the refined lengths (both evaluated with a PathRefiner).
Comparison compareRefined(const RoadmapEvaluation& original, const RoadmapEvaluation& sparse);

}  // namespace rsec
