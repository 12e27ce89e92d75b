#include "rsec/core/contraction/stretch_repair.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "rsec/core/contraction/detail/local_paths.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/graph/path_search.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/base/stopwatch.h"

namespace rsec {

void StretchRepairSettings::validate() const {
  if (!(stretch >= 1) || !std::isfinite(stretch)) throw SettingsError("repair_stretch: must be a number >= 1");
  if (max_passes == 0) throw SettingsError("repair_passes: at least 1");
}

namespace {

struct Pair {
  std::size_t a, b;  // indices into the bounded vertices
  double reference;  // through the original roadmap
};

template <class Sc>
class Repair {
 public:
  using Roadmap = typename Sc::Roadmap;
  using Query = BasicQuery<typename Sc::State>;

  Repair(const Sc& scenario, const Roadmap& original, Roadmap& sparse, const Executor& ex,
         const StretchRepairSettings& st, StretchRepairStats& stats)
      : scenario_(scenario), o_(original), g_(sparse), querier_(scenario, original, ex),
        planner_(scenario.space, *scenario.world),
        ex_(ex), st_(st), stats_(stats) {
    ids_ = g_.vertexIds();
    for (VertexId v : ids_)
      for (VertexId a : g_.ancestors(v)) owner_[a] = v;
    connections_.resize(ids_.size());
    ex_.forEach(ids_.size(), [&](std::size_t i) { connections_[i] = querier_.connect(g_.state(ids_[i])); });
    referenceDistances();
  }

  // One pass over every pair; the number repaired.
  std::size_t pass() {
    const auto beyond = pairsBeyond();
    if (stats_.passes++ == 0) stats_.violations = beyond.size();
    stats_.unrepaired = 0;
    std::size_t repaired = 0;
    for (const Pair& p : beyond) {
      if (holds(p)) continue;  // an earlier repair of this pass mended it
      if (repair(p)) ++repaired;
      else ++stats_.unrepaired;
    }
    return repaired;
  }

  // Every training query within the bound, or what passes could mend.
  void repairQueries(const std::vector<Query>& queries) {
    // Each query's route through the original: its length bounds the sparse
    // path, its vertices are what a repair brings back.
    std::vector<std::optional<FoundPath>> original(queries.size());
    ex_.forEach(queries.size(), [&](std::size_t i) { original[i] = querier_.shortestRoute(queries[i]); });
    std::vector<std::optional<double>> reference(queries.size());
    for (std::size_t i = 0; i < queries.size(); ++i)
      if (original[i]) reference[i] = original[i]->length;
    for (unsigned pass = 0; pass < st_.max_passes; ++pass) {
      const auto beyond = queriesBeyond(queries, reference);
      if (pass == 0) stats_.query_violations = beyond.size();
      std::size_t repaired = 0;
      for (std::size_t i : beyond)
        if (!queryHolds(queries[i], *reference[i])) restoreQueryPath(original[i]->vertices), ++repaired;
      stats_.queries_repaired += repaired;
      if (repaired == 0) break;
    }
    stats_.queries_unrepaired = queriesBeyond(queries, reference).size();
  }

  std::uint64_t collisionChecks() const {
    return planner_.counts().collision + querier_.counts().collision + sparse_query_checks_;
  }

 private:
  // Through the original roadmap, each vertex joined to it as a query is
  // (one multi-source Dijkstra per vertex, in parallel).
  void referenceDistances() {
    std::vector<VertexId> ends;
    for (const auto& c : connections_)
      for (const PathEnd& e : c) ends.push_back(e.vertex);
    std::ranges::sort(ends);
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    const auto at = [&](VertexId v) { return std::ranges::lower_bound(ends, v) - ends.begin(); };
    const std::size_t n = ids_.size();
    reference_.assign(n, std::vector<double>(n, kUnreached));
    ex_.forEach(n, [&](std::size_t i) {
      if (connections_[i].empty()) return;
      const auto d = graphDistances(o_, connections_[i], ends);
      for (std::size_t j = 0; j < n; ++j)
        for (const PathEnd& e : connections_[j]) reference_[i][j] = std::min(reference_[i][j], d[at(e.vertex)] + e.cost);
    });
  }

  // Pairs (i < j) whose sparse distance exceeds the bound, shortest reference first.
  std::vector<Pair> pairsBeyond() {
    const std::size_t n = ids_.size();
    std::vector<std::vector<Pair>> found(n);
    ex_.forEach(n, [&](std::size_t i) {
      const std::vector<VertexId> later(ids_.begin() + static_cast<std::ptrdiff_t>(i) + 1, ids_.end());
      const auto d = graphDistances(g_, ids_[i], later);
      for (std::size_t j = i + 1; j < n; ++j)
        if (reference_[i][j] != kUnreached && d[j - i - 1] > st_.stretch * reference_[i][j] * (1 + 1e-12))
          found[i].push_back({i, j, reference_[i][j]});
    });
    stats_.pairs = n * (n - 1) / 2;
    std::vector<Pair> out;
    for (auto& f : found) out.insert(out.end(), f.begin(), f.end());
    std::ranges::stable_sort(out, {}, &Pair::reference);
    return out;
  }

  bool holds(const Pair& p) const {
    const VertexId b[] = {ids_[p.b]};
    return graphDistances(g_, ids_[p.a], b, st_.stretch * p.reference * (1 + 1e-12))[0] != kUnreached;
  }

  bool repair(const Pair& p) {
    const VertexId a = ids_[p.a], b = ids_[p.b];
    if (planner_.motionValid(g_.state(a), g_.state(b))) {
      g_.addEdge(a, b);
      ++stats_.direct_edges;
      return true;
    }
    return restorePath(p);
  }

  // The original roadmap's shortest path between the two as queries: from
  // a, through original vertices brought back (or brought back before), to b.
  bool restorePath(const Pair& p) {
    BasicPathSearch<Roadmap> search(o_);
    const auto path = search.path(connections_[p.a], connections_[p.b], g_.state(ids_[p.b]));
    if (!path) return false;
    VertexId previous = ids_[p.a];
    for (VertexId x : path->vertices) {
      const VertexId copy = restoredVertex(x);
      if (g_.addEdge(previous, copy)) ++stats_.restored_edges;
      previous = copy;
    }
    if (g_.addEdge(previous, ids_[p.b])) ++stats_.restored_edges;
    return true;
  }

  // Training queries (answered by the original) beyond the bound on the
  // sparse roadmap as it is now, or unanswered; shortest reference first.
  std::vector<std::size_t> queriesBeyond(const std::vector<Query>& queries,
                                         const std::vector<std::optional<double>>& reference) {
    const BasicRoadmapQuerier<Sc> sparse(scenario_, g_, ex_, CertificateMode::Off);
    std::vector<char> beyond(queries.size(), 0);
    ex_.forEach(queries.size(), [&](std::size_t i) {
      if (!reference[i]) return;
      const auto length = sparse.shortestPath(queries[i]);
      beyond[i] = !length || *length > st_.stretch * *reference[i] * (1 + 1e-12);
    });
    sparse_query_checks_ += sparse.counts().collision;
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < queries.size(); ++i)
      if (beyond[i]) out.push_back(i);
    std::ranges::stable_sort(out, {}, [&](std::size_t i) { return *reference[i]; });
    return out;
  }

  bool queryHolds(const Query& q, double reference) {
    const BasicRoadmapQuerier<Sc> sparse(scenario_, g_, SerialExecutor(), CertificateMode::Off);
    const auto length = sparse.shortestPath(q);
    sparse_query_checks_ += sparse.counts().collision;
    return length && *length <= st_.stretch * reference * (1 + 1e-12);
  }

  // A query's original path back: its vertices and edges, the first and the
  // last anchored to the vertices that held them when the motion is valid,
  // so that the path joins the rest of the roadmap.
  void restoreQueryPath(std::span<const VertexId> xs) {
    VertexId previous = kNoVertex;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const VertexId holder = owner_.at(xs[i]);
      const VertexId copy = restoredVertex(xs[i]);
      if (previous != kNoVertex && g_.addEdge(previous, copy)) ++stats_.restored_edges;
      const bool end = i == 0 || i + 1 == xs.size();
      if (end && copy != holder && planner_.motionValid(g_.state(copy), g_.state(holder)) && g_.addEdge(copy, holder))
        ++stats_.restored_edges;
      previous = copy;
    }
  }

  // The original vertex back as a vertex of its own, taken out of the
  // ancestors of the vertex that holds it (the drift bound still holds).
  VertexId restoredVertex(VertexId original) {
    VertexId& owner = owner_.at(original);
    const VertexId copy = g_.splitOffAncestor(owner, original);
    if (copy != owner) owner = copy, ++stats_.restored_vertices;
    return copy;
  }

  const Sc& scenario_;
  const Roadmap& o_;
  Roadmap& g_;
  const BasicRoadmapQuerier<Sc> querier_;  // joins a state to the original roadmap
  BasicLocalPlanner<Sc> planner_;
  const Executor& ex_;
  const StretchRepairSettings& st_;
  StretchRepairStats& stats_;
  std::vector<VertexId> ids_;                     // the vertices whose pairs are bounded (sorted)
  std::vector<std::vector<PathEnd>> connections_;  // each one's joins to the original roadmap
  std::vector<std::vector<double>> reference_;
  std::map<VertexId, VertexId> owner_;  // original vertex -> the sparse vertex that holds it
  std::uint64_t sparse_query_checks_ = 0;  // of the training queries on the sparse roadmap
};

}  // namespace

template <class Sc>
typename Sc::Roadmap repairStretch(const Sc& scenario, const typename Sc::Roadmap& original, typename Sc::Roadmap sparse,
                                   const Executor& executor, const StretchRepairSettings& settings,
                                   StretchRepairStats* stats) {
  settings.validate();
  const Stopwatch clock;
  StretchRepairStats st;
  if (sparse.vertexCount() > 1) {
    Repair<Sc> repair(scenario, original, sparse, executor, settings, st);
    while (repair.pass() > 0 && st.passes < settings.max_passes) {
    }
    if (settings.training_queries) repair.repairQueries(drawTrainingQueries(scenario, settings.training_queries, settings.seed));
    st.collision_checks = repair.collisionChecks();
  }
  st.seconds = clock.seconds();
  if (stats) *stats = st;
  return sparse;
}

template Roadmap repairStretch(const Scenario&, const Roadmap&, Roadmap, const Executor&, const StretchRepairSettings&,
                               StretchRepairStats*);
template JointRoadmap repairStretch(const RobotScenario&, const JointRoadmap&, JointRoadmap, const Executor&,
                                    const StretchRepairSettings&, StretchRepairStats*);

}  // namespace rsec
