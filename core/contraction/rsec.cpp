#include "rsec/core/contraction/rsec.h"

#include <algorithm>
#include <cstdio>

#include "rsec/core/contraction/detail/edge_table.h"
#include "rsec/core/contraction/detail/local_paths.h"
#include "rsec/core/contraction/detail/speculation_window.h"
#include "rsec/core/base/stopwatch.h"

namespace rsec {

namespace {

constexpr std::uint64_t kProgressEvery = 32;   // attempts between progress reports
constexpr std::uint64_t kPointSalt = 0x9017;   // streams of random contraction points
constexpr std::size_t kWindowPerThread = 8;    // speculation window, per thread, by default

}  // namespace

// Algorithm 3 of the paper: take the first edge of the queue; if it is
// contractible, contract it and queue around the new vertex, else park it.
// Evaluating an attempt reads the graph; committing it writes the graph.
template <class Sc>
class BasicRsec<Sc>::Loop {
 public:
  using State = typename Sc::State;
  using Attempt = BasicAttempt<State>;

  Loop(const Sc& sc, const RsecSettings& st, RsecStats& stats, Roadmap& g, const Executor& ex)
      : settings_(st),
        stats_(stats),
        g_(g),
        space_(sc.space),
        world_(*sc.world),
        planner_(sc.space, *sc.world, calibrateCertificates(sc, st.certificates, clearanceSlack(st))),
        executor_(ex),
        checker_(planner_, ex, st.drift * sc.diagonal(), st.relax),
        queue_(st.reinsert, policyOf(st.point).random ? st.redraws : 0),
        window_(windowSize(st, ex), ex, [this](Attempt& a) { evaluate(a); }) {
    const auto ids = g.vertexIds();
    radius_.assign(g.idBound(), 0.0);
    ex.forEach(ids.size(), [&](std::size_t i) {
      radius_[ids[i]] = BasicContractibilityChecker<Sc>::ancestorRadius(g, g.ancestors(ids[i]), g.state(ids[i]));
    });
    if (keepsClearances()) {
      clearance_.assign(g.idBound(), 0.0);
      ex.forEach(ids.size(), [&](std::size_t i) { clearance_[ids[i]] = planner_.clearance(g.state(ids[i])); });
    }
    queue_.reserve(g.edgeCount());
    std::vector<std::pair<VertexId, VertexId>> edges;
    g.forEachEdge([&](VertexId u, VertexId v, double) { edges.emplace_back(u, v); });
    learnMotionClearances(edges);
    for (const auto& [u, v] : edges) push(u, v);
  }

  // The next attempt in queue order, committed; false when the queue is empty.
  bool step(const AttemptObserver& observe) {
    Attempt* a = window_.next(queue_, g_);
    if (!a) return false;
    commit(*a, observe);
    return true;
  }

  std::size_t queued() const { return queue_.size(); }
  const BasicLocalPlanner<Sc>& planner() const { return planner_; }
  const BasicSpeculationWindow<State>& window() const { return window_; }

 private:
  static std::size_t windowSize(const RsecSettings& st, const Executor& ex) {
    if (st.window) return *st.window;
    return ex.concurrency() > 1 ? kWindowPerThread * static_cast<std::size_t>(ex.concurrency()) : 1;
  }

  // The least clearance of the motion's interior states and its ends. A
  // state of clearance c_k leaves the next (c_k - least) / step states
  // unasked: their clearance cannot be below the least found (a state
  // moves every robot point at most `step` further).
  double leastClearanceAlong(VertexId u, VertexId v) const {
    const State &a = g_.state(u), &b = g_.state(v);
    double least = std::min(clearance_[u], clearance_[v]);
    const unsigned n = space_.validSegmentCount(a, b);
    const double step = world_.displacementBound(a, b) / n;
    for (unsigned k = 1; k < n;) {
      const double c = planner_.clearance(space_.interpolate(a, b, static_cast<double>(k) / n));
      least = std::min(least, c);
      k += 1 + (step > 0 ? static_cast<unsigned>(std::min<double>(n, (c - least) / step)) : n);
    }
    return least;
  }

  // The clearance orders need exact clearances; certificates share them.
  static double clearanceSlack(const RsecSettings& st) {
    return policyOf(st.order).needsClearances() ? 0.0 : kCertificateSlack;
  }
  bool keepsClearances() const { return order_.needsClearances() || planner_.certificates().enabled; }

  double keyOf(VertexId u, VertexId v, std::uint64_t ticket) {
    const bool motions = order_.clearances == Clearances::Motions;
    return order_.key({g_, u, v, ticket, clearance_, motions ? *motion_clearance_.find(edgeKey(u, v)) : 0.0});
  }

  // The least clearance along each edge's motion, at the local planner's
  // states, in parallel, for the orders that read it: an edge's motion
  // never changes, so each is computed once, before the edge is first queued.
  void learnMotionClearances(std::span<const std::pair<VertexId, VertexId>> edges) {
    if (order_.clearances != Clearances::Motions) return;
    std::vector<double> found(edges.size());
    executor_.forEach(edges.size(), [&](std::size_t i) { found[i] = leastClearanceAlong(edges[i].first, edges[i].second); });
    for (std::size_t i = 0; i < edges.size(); ++i)
      motion_clearance_.insert(edgeKey(edges[i].first, edges[i].second), found[i]);
  }

  void push(VertexId u, VertexId v) {
    if (unreachable(u, v)) {
      ++stats_.retired;
      return;
    }
    queue_.push(u, v, keyOf(u, v, queue_.nextTicket()));
    ++stats_.queued;
  }

  // No point the policy can draw passes the drift test: an attempt would only
  // park the edge again, and leaving it out changes no other entry's order.
  bool unreachable(VertexId u, VertexId v) const {
    const VertexFacts facts{radius_, clearance_};
    return std::ranges::all_of(point_.fractions(),
                               [&](const auto& range) {
                                 return checker_.driftUnreachable(g_, facts, u, v, range[0], range[1]);
                               }) ||
           checker_.ancestorsApart(g_, facts, u, v);
  }

  // Runs in parallel with other evaluations: reads the graph and the vertex facts only.
  void evaluate(Attempt& a) const {
    VertexId u = a.entry.u, v = a.entry.v;
    if (point_.endpoint && g_.degree(v) > g_.degree(u)) std::swap(u, v);  // keep the busier end
    a.candidate = {u, v, contractionPoint(u, v, a.tries), point_.endpoint};
    a.stats = {};
    a.verdict = checker_.check(g_, {radius_, clearance_}, a.candidate, a.stats, a.suspect);
  }

  // Drawn from a stream keyed by (seed, edge, tries), so an attempt evaluated
  // ahead of its commit, or again, draws the same point.
  State contractionPoint(VertexId u, VertexId v, std::uint32_t tries) const {
    if (point_.endpoint) return g_.state(u);
    const double t = point_.random ? uniformAt(settings_.seed, kPointSalt, mixBits(edgeKey(u, v)) + tries)
                                   : point_.fractions()[0][0];
    return space_.interpolate(g_.state(u), g_.state(v), t);
  }

  void commit(const Attempt& a, const AttemptObserver& observe) {
    ++stats_.attempts;
    stats_.checks += a.stats;
    const auto [u, v, p, p_is_u] = a.candidate;
    queue_.countTry(u, v);
    const auto refuse = [&] {
      queue_.park(g_, a.entry.u, a.entry.v, a.verdict.blocker);
      if (observe) report(observe, a, {});
      window_.committed({});  // frees a
    };
    if (a.verdict.result != CheckResult::Contractible) return refuse();
    const auto& unjoined = a.verdict.unjoined;
    auto joined = g_.neighborUnion(u, v);
    if (!unjoined.empty()) std::erase_if(joined, [&](VertexId w) { return std::ranges::binary_search(unjoined, w); });
    if (!pathsAllow(a, joined)) return refuse();
    const auto common = order_.rekey == Rekey::CommonNeighbours ? g_.commonNeighbors(u, v) : std::vector<VertexId>{};
    queue_.forget(g_, u);
    queue_.forget(g_, v);
    const VertexId id = g_.contract(u, v, p, joined);
    ++stats_.contractions;
    if (!a.verdict.unjoined.empty()) ++stats_.relaxed_contractions, stats_.unjoined_neighbors += a.verdict.unjoined.size();
    radius_.push_back(BasicContractibilityChecker<Sc>::ancestorRadius(g_, g_.ancestors(id), p));
    if (keepsClearances()) clearance_.push_back(a.verdict.clearance_p > 0 ? a.verdict.clearance_p : planner_.clearance(p));
    reinsertAround(id, u, v);
    rekeyAround(id, common);
    std::vector<std::pair<VertexId, VertexId>> fresh;
    for (const auto& n : g_.neighbors(id)) fresh.emplace_back(id, n.id);
    learnMotionClearances(fresh);
    std::vector<VertexId> changed{u, v};
    for (const auto& n : g_.neighbors(id)) {
      push(id, n.id);
      changed.push_back(n.id);
    }
    if (observe) report(observe, a, id);
    window_.committed(changed);  // frees a
  }

  // The attempt as committed, with what the planner did since the last report.
  void report(const AttemptObserver& observe, const Attempt& a, std::optional<VertexId> p) {
    const CheckCounts now = planner_.counts();
    AttemptRecord r{a.entry.u, a.entry.v, a.tries, a.suspect, a.verdict.result, p.has_value(), a.verdict.blocker,
                    p.value_or(0), now.collision - reported_.collision, now.distance - reported_.distance,
                    since_report_.seconds()};
    reported_ = now;
    since_report_.restart();
    observe(g_, r);
  }

  // The relaxed contraction's and the stretch guard's tests. They
  // read paths beyond N(u) ∪ N(v), which the window's staleness test does
  // not watch, so they run here, at commit, on the graph as it stands.
  bool pathsAllow(const Attempt& a, std::span<const VertexId> joined) {
    const auto& unjoined = a.verdict.unjoined;
    if (unjoined.empty() && !settings_.max_stretch) return true;
    const auto& c = a.candidate;
    const BasicContractedView<Roadmap> view{g_, c.u, c.v, c.p, joined};
    if (!unjoined.empty() && !unjoinedStayClose(view, unjoined, settings_.relax_stretch)) {
      ++stats_.relax_refusals;
      return false;
    }
    if (settings_.max_stretch && !pathsStayShort(view, *settings_.max_stretch, executor_)) {
      ++stats_.stretch_refusals;
      return false;
    }
    return true;
  }

  // A contraction of (u, v) to p changed the neighbour sets of p's
  // neighbours: their parked edges may now pass (paper, Fig. 3). Under the
  // changed rule, so may the edges u or v blocked, wherever they are; the
  // others of p's neighbours only with a re-draw left.
  void reinsertAround(VertexId p, VertexId u, VertexId v) {
    const auto again = [&](VertexId a, VertexId b) {
      push(a, b);
      ++stats_.reinsertions;
    };
    for (VertexId gone : {u, v})
      for (const auto& [a, b] : queue_.takeBlockedBy(g_, gone)) again(a, b);
    for (const auto& n : g_.neighbors(p))
      for (VertexId x : queue_.takeParked(g_, n.id)) again(n.id, x);
  }

  // Keys stay those of the current graph: a contraction to p changes what
  // the order's policy names (the degree of the common neighbours of u and
  // v, or the neighbour sets of all of p's neighbours); their queued edges
  // whose key changed are pushed again (the old entry dies with its ticket).
  void rekeyAround(VertexId p, std::span<const VertexId> common) {
    const auto rekey = [&](VertexId w) {
      for (const auto& n : g_.neighbors(w))
        if (n.id != p && queue_.rekey(w, n.id, [&] { return keyOf(w, n.id, 0); })) ++stats_.rekeys;
    };
    if (order_.rekey == Rekey::CommonNeighbours)
      for (VertexId w : common) rekey(w);
    if (order_.rekey == Rekey::PointNeighbours)
      for (const auto& n : g_.neighbors(p)) rekey(n.id);
  }

  const RsecSettings& settings_;
  const EdgeOrderPolicy& order_ = policyOf(settings_.order);
  const ContractionPointPolicy& point_ = policyOf(settings_.point);
  RsecStats& stats_;
  Roadmap& g_;
  const typename Sc::Space& space_;
  const typename Sc::World& world_;
  BasicLocalPlanner<Sc> planner_;
  const Executor& executor_;
  BasicContractibilityChecker<Sc> checker_;
  EdgeQueue queue_;
  BasicSpeculationWindow<State> window_;
  CheckCounts reported_{};  // the planner's counts at the last report, and the time since
  Stopwatch since_report_;
  std::vector<double> radius_;     // per vertex: its ancestor radius, for the drift pre-tests
  std::vector<double> clearance_;  // per vertex, for the clearance orders and certificates
  detail::EdgeTable<double> motion_clearance_;  // per edge, for the motion clearance order
};

template <class Sc>
BasicRsec<Sc>::BasicRsec(const Sc& scenario, RsecSettings settings, const Executor& executor)
    : scenario_(scenario), settings_(settings), executor_(executor) {
  settings_.validate();
}

template <class Sc>
BasicRsec<Sc>::~BasicRsec() = default;

template <class Sc>
auto BasicRsec<Sc>::run(Roadmap g, const ProgressFn& progress, const AttemptObserver& observe) -> Roadmap {
  const Stopwatch clock;
  stats_ = {};
  const double original_size = roadmapSize(g);
  Loop loop(scenario_, settings_, stats_, g, executor_);
  while (loop.step(observe)) {
    const double compression = original_size / roadmapSize(g);
    if ((settings_.target_compression && compression >= *settings_.target_compression) ||
        (settings_.max_seconds && clock.seconds() >= *settings_.max_seconds)) {
      stats_.stopped_early = true;
      break;
    }
    if (progress && stats_.attempts % kProgressEvery == 0) {
      char detail[128];
      std::snprintf(detail, sizeof detail, "%llu contractions, |V| %zu, |E| %zu, compression %.2f",
                    static_cast<unsigned long long>(stats_.contractions), g.vertexCount(), g.edgeCount(), compression);
      // The attempts made and those queued: a re-inserted edge adds to the queue, so the total is a floor.
      progress(Progress{"contracting", stats_.attempts, stats_.attempts + loop.queued(), detail, "attempts"});
    }
  }
  stats_.local_planner_calls = loop.planner().callCount();
  stats_.collision_checks = loop.planner().counts().collision;
  stats_.distance_queries = loop.planner().counts().distance;
  stats_.wasted_evaluations = loop.window().wastedEvaluations();
  stats_.wasted_motion_checks = loop.window().wastedMotionChecks();
  stats_.seconds = clock.seconds();
  return g;
}

template class BasicRsec<Scenario>;
template class BasicRsec<RobotScenario>;

}  // namespace rsec
