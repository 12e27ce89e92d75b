#pragma once
// is_contractible (paper, Algorithms 1 and 4): may edge (u, v) be contracted
// to p? The bounded drift invariant over the ancestors of u and v, then the
// local planner from p to every neighbour that needs a new edge. The checks
// are independent predicates run through an Executor: serially they stop at
// the first failure; on TBB they run speculatively and the first failure
// cancels the rest. Either way the answer is the same, because it is the
// conjunction of the same predicates.
#include <cstdint>
#include <span>
#include <vector>

#include "executor.h"
#include "local_planner.h"
#include "roadmap.h"

namespace rsec {

struct CheckStats {
  std::uint64_t motion_checks = 0;   // local-planner calls started
  std::uint64_t motions_skipped = 0; // never started: an earlier failure decided the answer
  std::uint64_t drift_failures = 0;
  std::uint64_t motion_failures = 0;
};

enum class CheckResult { Contractible, DriftViolated, MotionBlocked };

class ContractibilityChecker {
 public:
  ContractibilityChecker(const LocalPlanner& planner, const Executor& executor, double drift_bound)
      : planner_(planner), executor_(executor), drift_bound_(drift_bound) {}

  // `to_connect` are the vertices that would need a new edge to p (sorted ids).
  // p's own validity is the caller's business.
  CheckResult check(const Roadmap& g, VertexId u, VertexId v, const State& p, std::span<const VertexId> to_connect,
                    CheckStats& stats) const;

  bool driftHolds(const Roadmap& g, std::span<const VertexId> ancestors, const State& p) const;

  // Farthest from p first: long motions fail most often, so failures come early.
  static std::vector<VertexId> checkOrder(const Roadmap& g, const State& p, std::span<const VertexId> to_connect);

 private:
  const LocalPlanner& planner_;
  const Executor& executor_;
  double drift_bound_;  // absolute: already multiplied by the workspace diagonal
};

}  // namespace rsec
