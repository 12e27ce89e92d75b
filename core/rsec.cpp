#include "rsec.h"

#include <cstdio>
#include <queue>
#include <unordered_map>
#include <unordered_set>

namespace rsec {

namespace {

constexpr std::uint64_t kParked = ~0ULL;
constexpr std::uint64_t kProgressEvery = 256;  // attempts between progress reports

std::uint64_t edgeKey(VertexId u, VertexId v) {
  return (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
}

struct Entry {
  double key;
  std::uint64_t ticket;
  VertexId u, v;
  bool operator>(const Entry& o) const { return key != o.key ? key > o.key : ticket > o.ticket; }
};

}  // namespace

struct Rsec::Loop {
  const Scenario& scenario;
  const RsecSettings& settings;
  RsecStats& stats;
  Roadmap& g;
  LocalPlanner planner;
  ContractibilityChecker checker;
  Rng rng;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  struct Queued {
    std::uint64_t ticket;  // of the edge's live entry, or kParked
    double key;            // of that entry
  };
  std::unordered_map<std::uint64_t, Queued> tickets;         // edge -> its live entry
  std::vector<std::vector<VertexId>> parked_with;           // vertex -> other ends of its parked edges
  std::vector<double> radius;                               // per vertex: its ancestor radius, for the drift pre-tests
  std::vector<double> clearance;                            // per vertex, for the clearance order and certificates
  std::uint64_t next_ticket = 0;
  ContractionObserver observe;

  Loop(const Scenario& sc, const RsecSettings& st, RsecStats& stats_out, Roadmap& graph, const Executor& ex)
      : scenario(sc),
        settings(st),
        stats(stats_out),
        g(graph),
        planner(sc.space, *sc.world, calibrateCertificates(sc, st.certificates)),
        checker(planner, ex, st.drift * sc.workspaceDiagonal()),
        rng(mixBits(st.seed)) {
    const auto ids = g.vertexIds();
    radius.assign(g.idBound(), 0.0);
    ex.forEach(ids.size(), [&](std::size_t i) {
      radius[ids[i]] = ContractibilityChecker::ancestorRadius(g, g.ancestors(ids[i]), g.state(ids[i]));
    });
    if (keepsClearances()) {
      clearance.assign(g.idBound(), 0.0);
      ex.forEach(ids.size(), [&](std::size_t i) { clearance[ids[i]] = planner.clearance(g.state(ids[i])); });
    }
  }

  bool keepsClearances() const { return settings.heuristic == EdgeOrder::Clearance || planner.certificates().enabled; }

  bool dynamicKey() const {
    return settings.heuristic == EdgeOrder::DegSum || settings.heuristic == EdgeOrder::Compressibility;
  }

  // Lower is contracted first.
  double keyOf(VertexId u, VertexId v, std::uint64_t ticket) const {
    switch (settings.heuristic) {
      case EdgeOrder::DegSum: return static_cast<double>(g.degree(u) + g.degree(v));
      case EdgeOrder::Fifo: return static_cast<double>(ticket);
      case EdgeOrder::Compressibility: {
        const double common = static_cast<double>(g.commonNeighborCount(u, v));
        return -common / (static_cast<double>(g.degree(u) + g.degree(v)) - common);  // |N∩N| / |N∪N|, high first
      }
      case EdgeOrder::Clearance: return -std::min(clearance[u], clearance[v]);  // high first
    }
    return 0.0;
  }

  void push(VertexId u, VertexId v) {
    const std::uint64_t t = next_ticket++;
    const double key = keyOf(u, v, t);
    tickets[edgeKey(u, v)] = {t, key};
    queue.push(Entry{key, t, u, v});
  }

  bool live(const Entry& e) const {
    if (!g.alive(e.u) || !g.alive(e.v)) return false;
    const auto it = tickets.find(edgeKey(e.u, e.v));
    return it != tickets.end() && it->second.ticket == e.ticket;
  }

  bool parked(VertexId u, VertexId v) const {
    const auto it = tickets.find(edgeKey(u, v));
    return it != tickets.end() && it->second.ticket == kParked;
  }

  void park(VertexId u, VertexId v) {
    tickets[edgeKey(u, v)] = {kParked, 0.0};
    if (!settings.reinsert) return;
    remember(u, v);
    remember(v, u);
  }

  // A list may hold repeats (an edge parked again after a retry through its
  // other end) and ends whose edge is gone. Trimming both, keeping first
  // occurrences (their order is the order of re-insertion), bounds a list by
  // its vertex's degree once it outgrows it: O(|E|) in total.
  void remember(VertexId x, VertexId other) {
    auto& list = parked_with[x];
    list.push_back(other);
    if (list.size() <= 2 * g.degree(x) + 8) return;
    std::unordered_set<VertexId> seen;
    std::erase_if(list, [&](VertexId y) { return !g.hasEdge(x, y) || !seen.insert(y).second; });
  }

  // A contraction to p changed the neighbour sets of p's neighbours.
  void reinsertAround(VertexId p) {
    for (const auto& n : g.neighbors(p)) {
      for (VertexId x : parked_with[n.id]) {
        if (!parked(n.id, x) || !g.hasEdge(n.id, x)) continue;
        push(n.id, x);
        ++stats.queued;
        ++stats.reinsertions;
      }
      parked_with[n.id].clear();
    }
  }

  State contractionPoint(VertexId u, VertexId v, bool& u_is_point) {
    u_is_point = false;
    switch (settings.point) {
      case ContractionPoint::Random: return SE3Space::interpolate(g.state(u), g.state(v), uniform01(rng));
      case ContractionPoint::Midpoint: return SE3Space::interpolate(g.state(u), g.state(v), 0.5);
      case ContractionPoint::Endpoint: u_is_point = true; return g.state(u);
    }
    return g.state(u);
  }

  // Keys stay those of the current graph: a contraction to p changes the
  // degree of the common neighbours of u and v (deg_sum) and the neighbour
  // sets of all of p's neighbours (compressibility); their queued edges whose
  // key changed are pushed again (the old entry dies with its ticket).
  void rekeyAround(VertexId p, std::span<const VertexId> common) {
    if (!dynamicKey()) return;
    const auto rekey = [&](VertexId w) {
      for (const auto& n : g.neighbors(w)) {
        if (n.id == p) continue;
        const auto it = tickets.find(edgeKey(w, n.id));
        if (it == tickets.end() || it->second.ticket == kParked) continue;
        if (keyOf(w, n.id, 0) == it->second.key) continue;
        push(w, n.id);
        ++stats.rekeys;
      }
    };
    if (settings.heuristic == EdgeOrder::DegSum)
      for (VertexId w : common) rekey(w);
    else
      for (const auto& n : g.neighbors(p)) rekey(n.id);
  }

  void forget(VertexId x) {
    for (const auto& n : g.neighbors(x)) tickets.erase(edgeKey(x, n.id));
    parked_with[x] = {};
  }

  void attempt(VertexId u, VertexId v) {
    ++stats.attempts;
    bool u_is_point = false;
    if (settings.point == ContractionPoint::Endpoint && g.degree(v) > g.degree(u)) std::swap(u, v);  // keep the busier end
    const Candidate c{u, v, contractionPoint(u, v, u_is_point), u_is_point};
    const Verdict verdict = checker.check(g, {radius, clearance}, c, stats.checks);
    if (verdict.result != CheckResult::Contractible) {
      park(u, v);
      return;
    }
    const auto common = settings.heuristic == EdgeOrder::DegSum ? g.commonNeighbors(u, v) : std::vector<VertexId>{};
    forget(u);
    forget(v);
    const VertexId id = g.contract(u, v, c.p);
    ++stats.contractions;
    if (observe) observe(u, v, id);
    parked_with.resize(g.idBound());
    radius.push_back(ContractibilityChecker::ancestorRadius(g, g.ancestors(id), c.p));
    if (keepsClearances()) clearance.push_back(verdict.clearance_p > 0 ? verdict.clearance_p : planner.clearance(c.p));
    reinsertAround(id);
    rekeyAround(id, common);
    for (const auto& n : g.neighbors(id)) push(id, n.id), ++stats.queued;
  }
};

Rsec::Rsec(const Scenario& scenario, RsecSettings settings, const Executor& executor)
    : scenario_(scenario), settings_(settings), executor_(executor) {
  settings_.validate();
}

Roadmap Rsec::run(Roadmap g, const ProgressFn& progress, const ContractionObserver& observe) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  stats_ = {};
  const double original_size = roadmapSize(g);
  Loop loop(scenario_, settings_, stats_, g, executor_);
  loop.observe = observe;
  loop.parked_with.resize(g.idBound());
  g.forEachEdge([&](VertexId u, VertexId v, double) { loop.push(u, v), ++stats_.queued; });

  while (!loop.queue.empty()) {
    const Entry e = loop.queue.top();
    loop.queue.pop();
    if (!loop.live(e)) continue;
    loop.attempt(e.u, e.v);
    const double compression = original_size / roadmapSize(g);
    if ((settings_.target_compression && compression >= *settings_.target_compression) ||
        (settings_.max_seconds && elapsed() >= *settings_.max_seconds)) {
      stats_.stopped_early = true;
      break;
    }
    if (progress && stats_.attempts % kProgressEvery == 0) {
      char detail[128];
      std::snprintf(detail, sizeof detail, "queue %zu, |V| %zu, |E| %zu, compression %.2f", loop.queue.size(),
                    g.vertexCount(), g.edgeCount(), compression);
      progress(Progress{"contracting", stats_.attempts, 0, detail});
    }
  }
  stats_.local_planner_calls = loop.planner.callCount();
  stats_.collision_checks = loop.planner.counts().collision;
  stats_.distance_queries = loop.planner.counts().distance;
  stats_.invalid_points = stats_.checks.point_failures;
  stats_.seconds = elapsed();
  return g;
}

}  // namespace rsec
