#include "rsec.h"

#include <cstdio>
#include <queue>
#include <unordered_map>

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
  std::unordered_map<std::uint64_t, std::uint64_t> tickets;  // edge -> ticket of its live entry, or kParked
  std::vector<std::vector<VertexId>> parked_with;           // vertex -> other ends of its parked edges
  std::vector<double> clearance;                            // per vertex, for the clearance order
  std::uint64_t next_ticket = 0;

  Loop(const Scenario& sc, const RsecSettings& st, RsecStats& stats_out, Roadmap& graph, const Executor& ex)
      : scenario(sc),
        settings(st),
        stats(stats_out),
        g(graph),
        planner(sc.space, *sc.world),
        checker(planner, ex, st.drift * sc.workspaceDiagonal()),
        rng(mixBits(st.seed)) {
    if (settings.heuristic == EdgeOrder::Clearance) {
      clearance.assign(g.idBound(), 0.0);
      const auto ids = g.vertexIds();
      ex.forEach(ids.size(), [&](std::size_t i) { clearance[ids[i]] = sc.world->clearance(g.state(ids[i])); });
    }
  }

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
    tickets[edgeKey(u, v)] = t;
    ++stats.queued;
    queue.push(Entry{keyOf(u, v, t), t, u, v});
  }

  bool live(const Entry& e) const {
    if (!g.alive(e.u) || !g.alive(e.v)) return false;
    const auto it = tickets.find(edgeKey(e.u, e.v));
    return it != tickets.end() && it->second == e.ticket;
  }

  void park(VertexId u, VertexId v) {
    tickets[edgeKey(u, v)] = kParked;
    if (!settings.reinsert) return;
    parked_with[u].push_back(v);
    parked_with[v].push_back(u);
  }

  // A contraction to p changed the neighbour sets of p's neighbours.
  void reinsertAround(VertexId p) {
    for (const auto& n : g.neighbors(p)) {
      for (VertexId x : parked_with[n.id]) {
        const auto it = tickets.find(edgeKey(n.id, x));
        if (it == tickets.end() || it->second != kParked || !g.hasEdge(n.id, x)) continue;
        push(n.id, x);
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

  // The vertices that would need a new edge to p.
  std::vector<VertexId> toConnect(VertexId u, VertexId v, bool u_is_point) const {
    auto all = g.neighborUnion(u, v);
    if (!u_is_point) return all;
    std::erase_if(all, [&](VertexId w) { return g.hasEdge(u, w); });  // u's edges are valid already
    return all;
  }

  void forget(VertexId x) {
    for (const auto& n : g.neighbors(x)) tickets.erase(edgeKey(x, n.id));
  }

  void attempt(VertexId u, VertexId v) {
    ++stats.attempts;
    bool u_is_point = false;
    if (settings.point == ContractionPoint::Endpoint && g.degree(v) > g.degree(u)) std::swap(u, v);  // keep the busier end
    const State p = contractionPoint(u, v, u_is_point);
    if (!u_is_point && !scenario.world->isValid(p)) {
      ++stats.invalid_points;
      park(u, v);
      return;
    }
    const auto connect = toConnect(u, v, u_is_point);
    if (checker.check(g, u, v, p, connect, stats.checks) != CheckResult::Contractible) {
      park(u, v);
      return;
    }
    forget(u);
    forget(v);
    const VertexId id = g.contract(u, v, p);
    ++stats.contractions;
    parked_with.resize(g.idBound());
    if (settings.heuristic == EdgeOrder::Clearance) clearance.push_back(scenario.world->clearance(p));
    reinsertAround(id);
    for (const auto& n : g.neighbors(id)) push(id, n.id);
  }
};

Rsec::Rsec(const Scenario& scenario, RsecSettings settings, const Executor& executor)
    : scenario_(scenario), settings_(settings), executor_(executor) {
  settings_.validate();
}

Roadmap Rsec::run(Roadmap g, const ProgressFn& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const std::uint64_t checks0 = scenario_.world->checkCount();
  stats_ = {};
  const double original_size = roadmapSize(g);
  Loop loop(scenario_, settings_, stats_, g, executor_);
  loop.parked_with.resize(g.idBound());
  g.forEachEdge([&](VertexId u, VertexId v, double) { loop.push(u, v); });

  while (!loop.queue.empty()) {
    const Entry e = loop.queue.top();
    loop.queue.pop();
    if (!loop.live(e)) continue;
    if (loop.dynamicKey() && loop.keyOf(e.u, e.v, e.ticket) != e.key) {
      loop.push(e.u, e.v);
      ++stats_.rekeys;
      --stats_.queued;
      continue;
    }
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
  stats_.collision_checks = scenario_.world->checkCount() - checks0;
  stats_.seconds = elapsed();
  return g;
}

}  // namespace rsec
