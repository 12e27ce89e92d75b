#include "rsec/core/evaluation/evaluation.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "rsec/core/base/enum_names.h"
#include "rsec/core/graph/nearest.h"
#include "rsec/core/graph/path_search.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/base/stopwatch.h"

namespace rsec {

namespace {
constexpr std::uint64_t kQuerySalt = 0x9e1, kSampleSalt = 0xc0, kTrainingSalt = 0x7a1, kVertexPairSalt = 0x5e7;

template <class Sc>
QueriesOf<Sc> queriesOf(const Sc& s, std::size_t n, std::uint64_t seed, std::uint64_t salt) {
  const BasicLocalPlanner<Sc> planner(s.space, *s.world);
  QueriesOf<Sc> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = {sampleValidState(s, planner, seed, salt, 2 * i), sampleValidState(s, planner, seed, salt, 2 * i + 1)};
  return out;
}

}  // namespace

template <class Sc>
QueriesOf<Sc> drawQueries(const Sc& s, std::size_t n, std::uint64_t seed) {
  return queriesOf(s, n, seed, kQuerySalt);
}

template <class Sc>
QueriesOf<Sc> drawTrainingQueries(const Sc& s, std::size_t n, std::uint64_t seed) {
  return queriesOf(s, n, seed, kTrainingSalt);
}

template <class Sc>
std::vector<typename Sc::State> drawConnectivitySamples(const Sc& s, std::size_t n, std::uint64_t seed) {
  const BasicLocalPlanner<Sc> planner(s.space, *s.world);
  std::vector<typename Sc::State> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = sampleValidState(s, planner, seed, kSampleSalt, i);
  return out;
}

template <class Sc>
BasicRoadmapQuerier<Sc>::BasicRoadmapQuerier(const Sc& scenario, const Roadmap& g, const Executor& executor,
                                             CertificateMode certificates, unsigned k)
    : g_(g),
      planner_(scenario.space, *scenario.world, calibrateCertificates(scenario, certificates)),
      ids_(g.vertexIds()),
      k_(k ? k : prmStarK(g.vertexCount(), g.metric().dimension())) {
  states_.reserve(ids_.size());
  for (VertexId v : ids_) states_.push_back(g.state(v));
  if (!planner_.certificates().enabled) return;
  clearance_.resize(states_.size());
  executor.forEach(states_.size(), [&](std::size_t i) { clearance_[i] = planner_.clearance(states_[i]); });
}

template <class Sc>
struct BasicRoadmapQuerier<Sc>::End {
  State q;
  double clearance = 0;
  std::vector<NeighborCandidate> nearest;  // by distance
  std::vector<char> valid;                 // per candidate: its motion checked and valid
  std::vector<Connection> joins;           // the candidates not refused, as the search reads them
  bool all_checked = false;
};

template <class Sc>
auto BasicRoadmapQuerier<Sc>::candidates(const State& q) const -> End {
  End e{q, 0.0, kNearest(g_.metric(), std::span<const State>(states_), q, k_), {}, {}, false};
  if (!clearance_.empty() && !e.nearest.empty()) e.clearance = planner_.clearance(q);
  e.valid.assign(e.nearest.size(), 0);
  for (const auto& c : e.nearest) e.joins.push_back({ids_[c.index], c.distance});
  return e;
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::motionValid(const End& e, std::size_t i) const -> bool {
  const std::size_t v = e.nearest[i].index;
  return planner_.motionValid(e.q, e.clearance, states_[v], clearance_.empty() ? 0.0 : clearance_[v]);
}

// A refusal costs either a new search without the refused join, or checking
// every other candidate so that the next search is the last. Searching again
// while the query's searches have cost less than its motions keeps the two
// within a factor of each other (new searches on a sparse roadmap, the checks
// on a dense one). The shortest valid path is the same either way.
template <class Sc>
auto BasicRoadmapQuerier<Sc>::confirm(End& e, VertexId v, QueryCost& cost) const -> bool {
  if (e.all_checked) return true;
  const auto i = static_cast<std::size_t>(
      std::ranges::find_if(e.nearest, [&](const NeighborCandidate& c) { return ids_[c.index] == v; }) -
      e.nearest.begin());
  const Stopwatch motion;
  const bool valid = e.valid[i] || (e.valid[i] = motionValid(e, i));
  cost.motion_seconds += motion.seconds();
  if (valid) return true;
  if (cost.search_seconds < cost.motion_seconds) {
    std::erase_if(e.joins, [&](const Connection& c) { return c.vertex == v; });
    return false;
  }
  e.joins.clear();
  for (std::size_t j = 0; j < e.nearest.size(); ++j)
    if (j != i && (e.valid[j] || motionValid(e, j))) e.joins.push_back({ids_[e.nearest[j].index], e.nearest[j].distance});
  e.all_checked = true;
  return false;
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::connect(const State& q) const -> std::vector<Connection> {
  const End e = candidates(q);
  std::vector<Connection> out;
  for (std::size_t i = 0; i < e.nearest.size(); ++i)
    if (motionValid(e, i)) out.push_back(e.joins[i]);
  return out;
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::connects(const State& q) const -> bool {
  const End e = candidates(q);
  for (std::size_t i = 0; i < e.nearest.size(); ++i)
    if (motionValid(e, i)) return true;
  return false;
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::joinsDirectly(const End& start, const End& goal) const -> bool {
  const double d = g_.distance(start.q, goal.q);
  const bool near = goal.nearest.size() < k_ || d < goal.nearest.back().distance;
  return near && planner_.motionValid(start.q, start.clearance, goal.q, goal.clearance);
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::shortestRoute(const Query& q) const -> std::optional<FoundPath> { return route(q, false); }

// With `direct`, a valid straight motion between the ends is the shortest path there is.
template <class Sc>
auto BasicRoadmapQuerier<Sc>::route(const Query& q, bool direct) const -> std::optional<FoundPath> {
  End from = candidates(q.start), to = candidates(q.goal);
  if (direct && joinsDirectly(from, to)) return FoundPath{g_.distance(q.start, q.goal), {}};
  BasicPathSearch<Roadmap> search(g_);
  QueryCost cost;
  for (;;) {
    const Stopwatch clock;
    const auto found = search.path(from.joins, to.joins, q.goal);
    cost.search_seconds += clock.seconds();
    if (!found) return std::nullopt;
    // Both ends are confirmed (no short-circuit): a refusal at one end need not wait for the other's.
    const bool start_valid = confirm(from, found->vertices.front(), cost);
    if (confirm(to, found->vertices.back(), cost) && start_valid) return found;
  }
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::statesOf(const Query& q, const FoundPath& path) const -> std::vector<State> {
  std::vector<State> out{q.start};
  for (VertexId v : path.vertices) out.push_back(g_.state(v));
  out.push_back(q.goal);
  return out;
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::shortestPath(const Query& q) const -> std::optional<double> {
  const auto found = shortestRoute(q);
  return found ? std::optional(found->length) : std::nullopt;
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::pathStates(const Query& q) const -> std::optional<std::vector<State>> {
  const auto found = route(q, false);
  return found ? std::optional(statesOf(q, *found)) : std::nullopt;
}

template <class Sc>
auto BasicRoadmapQuerier<Sc>::planStates(const Query& q) const -> std::optional<std::vector<State>> {
  const auto found = route(q, true);
  return found ? std::optional(statesOf(q, *found)) : std::nullopt;
}

template <class Sc>
std::vector<std::optional<double>> joinedAlikeLengths(const Sc& s, const typename Sc::Roadmap& original,
                                                      const typename Sc::Roadmap& sparse, const QueriesOf<Sc>& queries,
                                                      const Executor& executor, CertificateMode certificates,
                                                      unsigned query_k) {
  const BasicRoadmapQuerier<Sc> through(s, sparse, executor, certificates, query_k),
      crossing(s, original, executor, certificates, query_k);
  std::vector<std::optional<double>> out(queries.size());
  executor.forEach(queries.size(), [&](std::size_t i) {
    const auto& q = queries[i];
    const auto found = through.shortestRoute(q);
    if (!found) return;
    const auto& a = sparse.state(found->vertices.front());
    const auto& b = sparse.state(found->vertices.back());
    const auto between = found->vertices.size() == 1 ? std::optional(0.0) : crossing.shortestPath({a, b});
    if (between) out[i] = sparse.distance(q.start, a) + *between + sparse.distance(b, q.goal);
  });
  return out;
}

namespace {

constexpr NameTable<QueryProtocol, 3> kProtocols{
    {{QueryProtocol::Joined, "joined"}, {QueryProtocol::Graph, "graph"}, {QueryProtocol::Vertices, "vertices"}}};

// Each pair's shortest path between the vertices its two originals were
// contracted into (0 when it is one vertex).
template <class G>
std::vector<std::optional<double>> pairLengths(const G& g, const VertexPairs& pairs, const Executor& executor) {
  std::vector<std::optional<double>> out(pairs.pairs.size());
  if (g.originalCount() != pairs.originals) return out;
  std::vector<VertexId> into(pairs.originals, kNoVertex);
  for (VertexId v : g.vertexIds())
    for (VertexId a : g.ancestors(v)) into[a] = v;
  executor.forEach(pairs.pairs.size(), [&](std::size_t i) {
    const VertexId a = into[pairs.pairs[i].first], b = into[pairs.pairs[i].second];
    if (a == kNoVertex || b == kNoVertex) return;
    if (a == b) {
      out[i] = 0.0;
      return;
    }
    BasicPathSearch<G> search(g);
    const PathEnd from{a, 0.0}, to{b, 0.0};
    out[i] = search.length({&from, 1}, {&to, 1}, g.state(b));
  });
  return out;
}

}  // namespace

std::string toString(QueryProtocol p) { return nameOf(kProtocols, p); }
QueryProtocol parseQueryProtocol(const std::string& name) { return parseName(kProtocols, name, "protocol"); }
std::vector<std::string> queryProtocolNames() { return namesOf(kProtocols); }

VertexPairs drawVertexPairs(std::size_t originals, std::size_t n, std::uint64_t seed) {
  VertexPairs out{originals, {}};
  if (originals < 2) return out;
  for (std::size_t i = 0; i < n; ++i) {
    Rng rng = indexedStream(seed, kVertexPairSalt, i);
    std::uniform_int_distribution<std::size_t> pick(0, originals - 1);
    const auto a = static_cast<VertexId>(pick(rng));
    VertexId b = a;
    while (b == a) b = static_cast<VertexId>(pick(rng));
    out.pairs.emplace_back(a, b);
  }
  return out;
}

template <class Sc>
RoadmapEvaluation evaluateRoadmap(const Sc& s, const typename Sc::Roadmap& g, const QueriesOf<Sc>& queries,
                                  const std::vector<typename Sc::State>& samples, const Executor& executor,
                                  CertificateMode certificates, const BasicPathRefiner<typename Sc::State>& refine,
                                  unsigned query_k, const VertexPairs& pairs) {
  const BasicRoadmapQuerier<Sc> querier(s, g, executor, certificates, query_k);
  RoadmapEvaluation out;
  out.lengths.resize(queries.size());
  out.graph_lengths.resize(queries.size());
  std::vector<double> seconds(queries.size(), 0.0);
  if (refine) out.refined_lengths.resize(queries.size());
  executor.forEach(queries.size(), [&](std::size_t i) {
    const Stopwatch clock;
    const auto found = querier.shortestRoute(queries[i]);
    seconds[i] = clock.seconds();  // the query's own time, not its refinement's
    if (!found) return;
    out.lengths[i] = found->length;
    const auto& q = queries[i];
    const auto& ends = found->vertices;
    out.graph_lengths[i] =
        std::max(0.0, found->length - g.distance(q.start, g.state(ends.front())) - g.distance(g.state(ends.back()), q.goal));
    if (refine) out.refined_lengths[i] = pathLength(g.metric(), refine(querier.statesOf(queries[i], *found), i));
  });
  out.pair_lengths = pairLengths(g, pairs, executor);
  std::vector<char> connects(samples.size(), 0);
  executor.forEach(samples.size(), [&](std::size_t i) { connects[i] = querier.connects(samples[i]); });

  std::size_t answered = 0;
  for (const auto& l : out.lengths) answered += l.has_value();
  double total_seconds = 0;
  for (double t : seconds) total_seconds += t;
  std::size_t connected = 0;
  for (char c : connects) connected += c;
  const auto share = [](std::size_t part, std::size_t all) { return all ? static_cast<double>(part) / all : 0.0; };
  out.answered_share = share(answered, queries.size());
  out.connectivity = share(connected, samples.size());
  out.mean_query_seconds = queries.empty() ? 0.0 : total_seconds / queries.size();
  out.vertices = g.vertexCount();
  out.edges = g.edgeCount();
  out.size = roadmapSize(g);
  out.checks = querier.counts();
  return out;
}

namespace {

// The per-query figures of queries both answer: mean, 95th percentile,
// worst, and the worst among the longer half (short queries stretch most).
void summarizeStretch(Comparison& c) {
  const auto& q = c.queries;
  c.common_answered = q.size();
  if (q.empty()) return;
  double sum_original = 0, sum_sparse = 0, sum_ratio = 0;
  const QueryStretch* worst = &q.front();
  for (const auto& s : q) {
    sum_original += s.original, sum_sparse += s.sparse, sum_ratio += s.ratio();
    if (s.ratio() > worst->ratio()) worst = &s;
  }
  const double n = static_cast<double>(q.size());
  c.path_degradation = sum_sparse / sum_original;
  c.mean_query_ratio = sum_ratio / n;
  c.worst_query_ratio = worst->ratio();
  c.worst_query_share = worst->original / (sum_original / n);
  double joining = 0, excess = 0;
  for (const auto& s : q)
    if (s.joined_alike) joining += *s.joined_alike - s.original, excess += s.sparse - s.original;
  if (excess > 0) c.join_excess_share = joining / excess;
  std::vector<double> ratios, lengths;
  for (const auto& s : q) ratios.push_back(s.ratio()), lengths.push_back(s.original);
  std::ranges::sort(ratios), std::ranges::sort(lengths);
  c.p95_query_ratio = ratios[static_cast<std::size_t>(std::ceil(0.95 * n)) - 1];
  const double median = lengths[(lengths.size() - 1) / 2];
  for (const auto& s : q)
    if (s.original >= median) c.worst_long_query_ratio = std::max(c.worst_long_query_ratio, s.ratio());
}

}  // namespace

template <class Metric>
double pathLength(const Metric& metric, const std::vector<typename Metric::State>& path) {
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i) length += metric.distance(path[i - 1], path[i]);
  return length;
}

Comparison compareRefined(const RoadmapEvaluation& original, const RoadmapEvaluation& sparse) {
  RoadmapEvaluation a = original, b = sparse;
  a.lengths = original.refined_lengths, b.lengths = sparse.refined_lengths;
  b.joined_alike_lengths.clear();  // of raw paths only
  return compare(a, b);
}

Comparison compare(const RoadmapEvaluation& original, const RoadmapEvaluation& sparse, QueryProtocol protocol) {
  Comparison c;
  const auto lengthsOf = [protocol](const RoadmapEvaluation& e) -> const std::vector<std::optional<double>>& {
    return protocol == QueryProtocol::Graph ? e.graph_lengths
           : protocol == QueryProtocol::Vertices ? e.pair_lengths
                                                 : e.lengths;
  };
  const auto &a = lengthsOf(original), &b = lengthsOf(sparse);
  static const std::vector<std::optional<double>> kNone;
  const auto& alike = protocol == QueryProtocol::Joined ? sparse.joined_alike_lengths : kNone;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (a[i] && b[i] && *a[i] > 0) c.queries.push_back({i, *a[i], *b[i], i < alike.size() ? alike[i] : std::nullopt});
  summarizeStretch(c);
  c.compression = sparse.size > 0 ? original.size / sparse.size : 0.0;
  c.vertex_share = original.vertices ? static_cast<double>(sparse.vertices) / original.vertices : 0.0;
  c.edge_share = original.edges ? static_cast<double>(sparse.edges) / original.edges : 0.0;
  return c;
}

#define RSEC_EVALUATION(Sc)                                                                                       \
  template QueriesOf<Sc> drawQueries(const Sc&, std::size_t, std::uint64_t);                                        \
  template QueriesOf<Sc> drawTrainingQueries(const Sc&, std::size_t, std::uint64_t);                                \
  template std::vector<Sc::State> drawConnectivitySamples(const Sc&, std::size_t, std::uint64_t);                   \
  template class BasicRoadmapQuerier<Sc>;                                                                           \
  template std::vector<std::optional<double>> joinedAlikeLengths(const Sc&, const Sc::Roadmap&, const Sc::Roadmap&,  \
                                                                 const QueriesOf<Sc>&, const Executor&,              \
                                                                 CertificateMode, unsigned);                          \
  template RoadmapEvaluation evaluateRoadmap(const Sc&, const Sc::Roadmap&, const QueriesOf<Sc>&,                   \
                                             const std::vector<Sc::State>&, const Executor&, CertificateMode,        \
                                             const BasicPathRefiner<Sc::State>&, unsigned, const VertexPairs&);     \
  template double pathLength(const Sc::Space::Metric&, const std::vector<Sc::State>&);
RSEC_EVALUATION(Scenario)
RSEC_EVALUATION(RobotScenario)
#undef RSEC_EVALUATION

}  // namespace rsec
