#pragma once
// is_contractible (paper, Algorithms 1 and 4): may edge (u, v) be contracted
// to p? Cheapest test first: the bounded drift invariant over the ancestors
// of u and v (decided by exact pre-tests where it can be), p's validity, then
// the local planner from p to every neighbour that needs a new edge, the
// motions least certified by known clearances first: a screen of every
// motion's first few states, the first motion in full (the probe), then the
// others. The motions are independent predicates run through an Executor:
// serially they stop at the first failure; on TBB the workers take them from
// a shared cursor and a failure cancels those after it. Either way the
// answer is the same, because it is the conjunction of the same predicates,
// and so is the blocker it reports: the first blocked motion in order.
// A suspect (a neighbour whose motion failed when the edge was last tried)
// goes first instead: retries of parked edges are most attempts on a dense
// roadmap, and their old blocker often blocks again. The order changes which
// checks run, never the answer.
// A relaxed checker tolerates up to `relax` blocked motions: the
// answer is then Contractible with those neighbours left unjoined, and it is
// still the same either way, because it is decided only once every motion
// has run (or once more than `relax` have failed); it reports no blocker.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/motion/local_planner.h"
#include "rsec/core/graph/roadmap.h"

namespace rsec {

struct CheckStats {
  std::uint64_t motion_checks = 0;    // local-planner calls started
  std::uint64_t motions_skipped = 0;  // never started: an earlier failure decided the answer
  std::uint64_t drift_failures = 0;
  std::uint64_t drift_scans = 0;      // ends whose ancestors were scanned (the pre-tests could not decide)
  std::uint64_t point_failures = 0;   // contraction point in collision
  std::uint64_t motion_failures = 0;
  std::uint64_t point_clearances = 0; // clearance of p computed for its certificate
  std::uint64_t screen_refutations = 0;  // blocked motions the screen found

  CheckStats& operator+=(const CheckStats& o);
  template <class F>
  void forEachFigure(F&& f) const {
    f("motion_checks", motion_checks), f("motions_skipped", motions_skipped), f("drift_failures", drift_failures);
    f("drift_scans", drift_scans), f("point_failures", point_failures), f("motion_failures", motion_failures);
    f("point_clearances", point_clearances), f("screen_refutations", screen_refutations);
  }
};

enum class CheckResult { Contractible, DriftViolated, PointInvalid, MotionBlocked };

// One proposed contraction.
template <class State>
struct BasicCandidate {
  VertexId u, v;
  State p;
  bool p_is_u = false;  // p is u's own state: valid, and u's edges need no check
};

// What the checker knows of the vertices besides the graph, indexed by id.
struct VertexFacts {
  std::span<const double> ancestor_radius;  // largest distance from a vertex's state to its ancestors
  std::span<const double> clearance;        // known clearances (0: unknown); may be empty

  double knownClearance(VertexId w) const { return clearance.empty() ? 0.0 : clearance[w]; }
};

struct Verdict {
  CheckResult result = CheckResult::Contractible;
  double clearance_p = 0;           // computed on the way (0: not computed)
  std::vector<VertexId> unjoined;  // relaxed: the neighbours p cannot join (sorted)
  std::optional<VertexId> blocker;  // MotionBlocked: the first blocked neighbour in check order (not relaxed)
};

// Sc: Scenario or RobotScenario.
template <class Sc>
class BasicContractibilityChecker {
 public:
  using State = typename Sc::State;
  using Roadmap = typename Sc::Roadmap;
  using Candidate = BasicCandidate<State>;

  BasicContractibilityChecker(const BasicLocalPlanner<Sc>& planner, const Executor& executor, double drift_bound,
                              std::size_t relax = 0);

  Verdict check(const Roadmap& g, const VertexFacts& facts, const Candidate& c, CheckStats& stats,
                std::optional<VertexId> suspect = {}) const;

  // Every ancestor of x within the drift bound of p; `radius` is x's ancestor radius.
  bool driftHolds(const Roadmap& g, VertexId x, double radius, const State& p, CheckStats& stats) const;

  // True when no contraction point at a fraction t in [t_lo, t_hi] of the way
  // from u to v can pass the drift pre-tests of both ends: t·|uv| must lie
  // within the bound of r(u), and (1 - t)·|uv| within it of r(v). States and
  // ancestors of live vertices never change, so such an edge can never be
  // contracted while u and v stand: it need not be queued at all.
  bool driftUnreachable(const Roadmap& g, const VertexFacts& facts, VertexId u, VertexId v, double t_lo,
                        double t_hi) const;
  // True when an ancestor of u and one of v lie more than twice the bound
  // apart: no point at all is within the bound of both. For the same reason
  // as above, such an edge need not be queued.
  bool ancestorsApart(const Roadmap& g, const VertexFacts& facts, VertexId u, VertexId v) const;

  // The suspect first (when it is one of them), then the motions from p that
  // the known clearances certify least of, longest first: they fail most
  // often, so failures come early.
  std::vector<VertexId> checkOrder(const Roadmap& g, const VertexFacts& facts, const State& p,
                                   std::span<const VertexId> to_connect, std::optional<VertexId> suspect = {}) const;

  // The largest distance from s to the original states of `ancestors`.
  static double ancestorRadius(const Roadmap& g, std::span<const VertexId> ancestors, const State& s);

 private:
  bool scanHolds(const Roadmap& g, std::span<const VertexId> ancestors, const State& p) const;
  // The suspect's motion (when p needs one) blocked within its screen.
  bool suspectBlocked(const Roadmap& g, const VertexFacts& facts, const Candidate& c, VertexId suspect) const;
  // The index in `order` of the lowest blocked motion, or nothing.
  std::optional<std::size_t> firstBlocked(const Roadmap& g, const VertexFacts& facts, const Candidate& c,
                                          std::span<const VertexId> order, Verdict& verdict, CheckStats& stats) const;
  Verdict relaxedMotions(const Roadmap& g, const VertexFacts& facts, const Candidate& c,
                         std::span<const VertexId> order, Verdict& verdict, CheckStats& stats) const;
  // The vertices that would need a new edge to p (sorted ids).
  static std::vector<VertexId> toConnect(const Roadmap& g, const Candidate& c);

  const BasicLocalPlanner<Sc>& planner_;
  const Executor& executor_;
  double drift_bound_;  // absolute: already multiplied by the workspace diagonal
  double margin_;       // of the pre-tests: covers rounding, so they never contradict a scan
  std::size_t relax_;   // blocked motions tolerated
};

using Candidate = BasicCandidate<State>;
using ContractibilityChecker = BasicContractibilityChecker<Scenario>;

}  // namespace rsec
