#include "rsec/core/ompl/rrt_connect.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <ompl/base/spaces/SO2StateSpace.h>

#include <functional>
#include <type_traits>

#include "rsec/core/base/stopwatch.h"
#include "rsec/core/ompl/ompl_bridge.h"

namespace rsec {

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace {

// Where the planner plans: the scenario's own OMPL space (ompl_bridge.h),
// except for a joint space with continuous joints, which OMPL's
// RealVectorStateSpace cannot hold: a compound of one bounded real line per
// joint and an SO2StateSpace per continuous one. Planning, unlike a stored
// roadmap, needs no metric equal to rsec's.
struct JointPlanningSpace {
  ob::SpaceInformationPtr si;
  std::function<void(const JointState&, ob::State*)> to;
  std::function<JointState(const ob::State*)> from;
};

bool hasContinuous(const JointSpace& j) {
  for (const JointLimits& l : j.joints())
    if (l.continuous) return true;
  return false;
}

JointPlanningSpace compoundFor(const RobotScenario& s, std::atomic<std::uint64_t>* checks) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  const auto& joints = s.space.joints();
  for (const JointLimits& l : joints) {
    if (l.continuous) {
      space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
      continue;
    }
    auto line = std::make_shared<ob::RealVectorStateSpace>(1);
    line->setBounds(l.lower, l.upper);
    space->addSubspace(line, 1.0);
  }
  const auto n = joints.size();
  const auto to = [n, &joints](const JointState& q, ob::State* out) {
    auto* c = out->as<ob::CompoundState>();
    for (std::size_t i = 0; i < n; ++i) {
      if (joints[i].continuous) c->as<ob::SO2StateSpace::StateType>(i)->value = q[static_cast<Eigen::Index>(i)];
      else c->as<ob::RealVectorStateSpace::StateType>(i)->values[0] = q[static_cast<Eigen::Index>(i)];
    }
  };
  const auto from = [n, &joints](const ob::State* in) {
    const auto* c = in->as<ob::CompoundState>();
    JointState q(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i)
      q[static_cast<Eigen::Index>(i)] = joints[i].continuous ? c->as<ob::SO2StateSpace::StateType>(i)->value
                                                             : c->as<ob::RealVectorStateSpace::StateType>(i)->values[0];
    return q;
  };
  space->setup();
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&s, checks, from](const ob::State* st) {
    checks->fetch_add(1, std::memory_order_relaxed);
    return s.world->isValid(from(st));
  });
  si->setStateValidityCheckingResolution(s.space.segmentFraction());
  si->setup();
  return {si, to, from};
}

template <class Sc>
JointPlanningSpace planningSpace(const Sc& s, std::atomic<std::uint64_t>* checks) {
  if constexpr (std::is_same_v<Sc, RobotScenario>)
    if (hasContinuous(s.space)) return compoundFor(s, checks);
  JointPlanningSpace p;
  p.si = ompl_bridge::omplSpaceFor(s, checks);
  return p;
}

}  // namespace

template <class Sc>
BasicRrtConnectResult<typename Sc::State> solveRrtConnect(const Sc& scenario, const typename Sc::State& start,
                                                          const typename Sc::State& goal, double time_limit,
                                                          std::uint64_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::atomic<std::uint64_t> checks{0};
  BasicRrtConnectResult<typename Sc::State> out;
  const JointPlanningSpace space = planningSpace(scenario, &checks);
  const auto& si = space.si;
  const auto toOmpl = [&](const typename Sc::State& q, ob::State* o) {
    if constexpr (std::is_same_v<Sc, RobotScenario>)
      if (space.to) return space.to(q, o);
    ompl_bridge::toOmpl(q, o);
  };
  const auto fromOmpl = [&](const ob::State* o) -> typename Sc::State {
    if constexpr (std::is_same_v<Sc, RobotScenario>)
      if (space.from) return space.from(o);
    return ompl_bridge::normalized(ompl_bridge::fromOmpl(o, scenario.space));
  };
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  ompl::base::ScopedState<> a(si), b(si);
  toOmpl(start, a.get());
  toOmpl(goal, b.get());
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
    for (const auto* s : p.getStates()) v.push_back(fromOmpl(s));
    return v;
  };
  if (out.solved) {
    og::PathGeometric path(*pdef->getSolutionPath()->template as<og::PathGeometric>());
    out.raw = states(path);
    const Stopwatch simplifying;
    og::PathSimplifier(si).simplifyMax(path);
    out.simplified = states(path);
    out.simplify_seconds = simplifying.seconds();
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
