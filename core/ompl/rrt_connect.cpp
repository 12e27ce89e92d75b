#include "rsec/core/ompl/rrt_connect.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "rsec/core/base/stopwatch.h"
#include "rsec/core/ompl/ompl_bridge.h"

namespace rsec {

namespace og = ompl::geometric;

template <class Sc>
BasicRrtConnectResult<typename Sc::State> solveRrtConnect(const Sc& scenario, const typename Sc::State& start,
                                                          const typename Sc::State& goal, double time_limit,
                                                          std::uint64_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::atomic<std::uint64_t> checks{0};
  BasicRrtConnectResult<typename Sc::State> out;
  const auto si = ompl_bridge::omplSpaceFor(scenario, &checks);
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  ompl::base::ScopedState<> a(si), b(si);
  ompl_bridge::toOmpl(start, a.get());
  ompl_bridge::toOmpl(goal, b.get());
  pdef->setStartAndGoalStates(a, b);
  og::RRTConnect planner(si);  // OMPL's default range
  {
    // Its samplers are drawn at set-up and its first solve: under the seed.
    const auto lock = ompl_bridge::reseedOmpl(seed ? seed : 1);
    planner.setProblemDefinition(pdef);
    planner.setup();
  }
  const Stopwatch clock;
  const ompl::base::PlannerStatus status = planner.solve(ompl::base::timedPlannerTerminationCondition(time_limit));
  out.solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
  const auto states = [&](og::PathGeometric& p) {
    std::vector<typename Sc::State> v;
    for (const auto* s : p.getStates()) v.push_back(ompl_bridge::normalized(ompl_bridge::fromOmpl(s, scenario.space)));
    return v;
  };
  if (out.solved) {
    og::PathGeometric path(*pdef->getSolutionPath()->template as<og::PathGeometric>());
    out.raw = states(path);
    const Stopwatch simplify;
    og::PathSimplifier(si).simplifyMax(path);
    out.simplify_seconds = simplify.seconds();
    out.simplified = states(path);
  }
  out.seconds = clock.seconds();
  out.collision_checks = checks.load();
  return out;
}

template BasicRrtConnectResult<State> solveRrtConnect(const Scenario&, const State&, const State&, double,
                                                      std::uint64_t);
template BasicRrtConnectResult<JointState> solveRrtConnect(const RobotScenario&, const JointState&, const JointState&,
                                                           double, std::uint64_t);

}  // namespace rsec
