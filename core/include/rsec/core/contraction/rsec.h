#pragma once
// RSEC, Roadmap Sparsification by Edge Contraction (paper, Algorithm 3).
//
// The loop commits serially and deterministically, in queue order (see
// detail/edge_queue.h for the queue's rules); a speculation window evaluates the
// next attempts in parallel ahead of their commit (detail/speculation_window.h), so
// a seed gives the same roadmap at any thread count and window size.
//  - Keys follow the current graph: after a contraction every queued edge
//    whose key changed is pushed again with its new key.
//  - After a contraction to p, every edge of p is pushed.
//  - With re-insertion, an edge whose contraction failed is parked; it is
//    pushed again when a later contraction changes the neighbour set of one
//    of its endpoints (an endpoint is adjacent to the new vertex), because
//    only then can the same check answer differently (paper, Fig. 3).
// Termination: a contraction removes a vertex, so there are fewer than |V| of
// them; between two contractions an edge is attempted at most once (a failed
// edge stays parked until the next contraction).
#include <cstdint>
#include <functional>
#include <optional>

#include "rsec/core/contraction/detail/contractibility.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/base/progress.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/contraction/rsec_settings.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

struct RsecStats {
  std::uint64_t attempts = 0;          // edges popped and checked
  std::uint64_t contractions = 0;      // successful ones
  std::uint64_t relaxed_contractions = 0;  // contractions that left neighbours unjoined
  std::uint64_t unjoined_neighbors = 0;    // neighbours they left
  std::uint64_t relax_refusals = 0;        // an unjoined neighbour would have strayed too far from p
  std::uint64_t stretch_refusals = 0;      // refused by the stretch guard
  std::uint64_t reinsertions = 0;      // parked edges pushed again
  std::uint64_t rekeys = 0;            // entries pushed again with a changed key
  std::uint64_t wasted_evaluations = 0;   // speculative evaluations thrown away (made again, or never committed)
  std::uint64_t wasted_motion_checks = 0; // local-planner calls those evaluations had started
  std::uint64_t queued = 0;            // pushes other than re-keys: bounds the attempts
  std::uint64_t retired = 0;           // edges never queued: no point on them can meet the drift bound
  std::uint64_t local_planner_calls = 0;
  std::uint64_t collision_checks = 0;  // this run's own, whatever else shares the world
  std::uint64_t distance_queries = 0;  // clearances: for certificates and the clearance order
  CheckStats checks;
  double seconds = 0;
  bool stopped_early = false;          // by target compression or time limit

  // Each figure by name, for what prints and records them (f(name, value)).
  template <class F>
  void forEachFigure(F&& f) const {
    f("attempts", attempts), f("contractions", contractions), f("relaxed_contractions", relaxed_contractions);
    f("unjoined_neighbors", unjoined_neighbors), f("relax_refusals", relax_refusals);
    f("stretch_refusals", stretch_refusals), f("reinsertions", reinsertions), f("rekeys", rekeys);
    f("wasted_evaluations", wasted_evaluations), f("wasted_motion_checks", wasted_motion_checks);
    f("queued", queued), f("retired", retired), f("local_planner_calls", local_planner_calls);
    f("collision_checks", collision_checks), f("distance_queries", distance_queries);
    f("stopped_early", stopped_early), f("checks", checks);
  }
};

// One committed attempt, as the loop decided it. Its checks and seconds are
// what the planner did since the previous commit: the attempt's own work at
// one thread; at more, speculation mixes in the work of the attempts after it.
struct AttemptRecord {
  VertexId u = 0, v = 0;            // the edge
  std::uint32_t tries = 0;          // its tries before this one
  std::optional<VertexId> suspect = std::nullopt;  // the neighbour checked first (its last blocker)
  CheckResult result = CheckResult::Contractible;  // the checker's verdict
  bool contracted = false;          // false also when the relaxed test or the stretch guard refused
  std::optional<VertexId> blocker = std::nullopt;  // a neighbour whose motion failed (MotionBlocked)
  VertexId p = 0;                   // the new vertex, when contracted
  std::uint64_t collision_checks = 0, distance_queries = 0;
  double seconds = 0;
};

// Called after each committed attempt, in commit order, with the graph as it
// stands after it.
template <class G>
using BasicAttemptObserver = std::function<void(const G& g, const AttemptRecord& a)>;
using AttemptObserver = BasicAttemptObserver<Roadmap>;

// Sc: Scenario or RobotScenario.
template <class Sc>
class BasicRsec {
 public:
  using Roadmap = typename Sc::Roadmap;
  using AttemptObserver = BasicAttemptObserver<Roadmap>;

  BasicRsec(const Sc& scenario, RsecSettings settings, const Executor& executor);
  BasicRsec(const Sc&, RsecSettings, const Executor&&) = delete;  // the executor must outlive it
  ~BasicRsec();
  Roadmap run(Roadmap g, const ProgressFn& progress = {}, const AttemptObserver& observe = {});
  const RsecStats& stats() const { return stats_; }
  const RsecSettings& settings() const { return settings_; }

 private:
  class Loop;
  const Sc& scenario_;
  RsecSettings settings_;
  const Executor& executor_;
  RsecStats stats_;
};

using Rsec = BasicRsec<Scenario>;
using JointRsec = BasicRsec<RobotScenario>;

}  // namespace rsec
