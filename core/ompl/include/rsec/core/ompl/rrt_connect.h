#pragma once
// OMPL's RRTConnect on an rsec scenario, as a MoveIt user runs it: the
// scenario's world as the validity checker, OMPL's discrete motion
// validator at the scenario's resolution, OMPL's default range, a time
// limit, then OMPL's PathSimplifier (simplifyMax) on the path found.
// Sc: Scenario or RobotScenario.
#include <cstdint>
#include <vector>

namespace rsec {

template <class State>
struct BasicRrtConnectResult {
  bool solved = false;            // an exact solution within the time
  double seconds = 0;             // planning, then simplifying
  double simplify_seconds = 0;    // of `seconds`, the simplifier's
  std::vector<State> raw, simplified;
  std::uint64_t collision_checks = 0;  // the planner's and the simplifier's
};

template <class Sc>
BasicRrtConnectResult<typename Sc::State> solveRrtConnect(const Sc& scenario, const typename Sc::State& start,
                                                          const typename Sc::State& goal, double time_limit,
                                                          std::uint64_t seed);

}  // namespace rsec
