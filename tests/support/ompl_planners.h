#pragma once
// OMPL's own og::PRMstar on a scenario, as a user of OMPL runs it, and the
// degree histograms its roadmaps are compared by.
#include <ompl/geometric/planners/prm/PRMstar.h>

#include <cmath>
#include <map>

#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/graph/roadmap.h"

namespace rsec::test {

// Until it has `vertices` milestones: its growth alone, or solve() (growth
// and expansion in turn, by time). Start and goal are the given states.
// `check`, when given, replaces the scenario's world as OMPL's validity checker.
inline Roadmap omplsPrmStar(const Scenario& s, const State& start, const State& goal, unsigned vertices,
                            std::uint64_t seed, bool solve, ompl::base::StateValidityCheckerFn check = nullptr) {
  const auto lock = ompl_bridge::reseedOmpl(seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto si = ompl_bridge::omplSpaceFor(s);
  if (check) si->setStateValidityChecker(check);
  ompl::geometric::PRMstar planner(si);
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  ompl::base::ScopedState<> a(si), b(si);
  ompl_bridge::toOmpl(start, a.get()), ompl_bridge::toOmpl(goal, b.get());
  pdef->setStartAndGoalStates(a, b);
  planner.setProblemDefinition(pdef);
  planner.setup();
  const ompl::base::PlannerTerminationCondition enough([&] { return planner.milestoneCount() >= vertices; });
  if (solve) planner.solve(enough);
  else planner.growRoadmap(enough);
  ompl::base::PlannerData data(si);
  planner.getPlannerData(data);
  return ompl_bridge::roadmapOf(data, s.space);
}

// The share of vertices of each degree, in buckets of 4.
inline std::map<std::size_t, double> degreeShares(const Roadmap& g) {
  std::map<std::size_t, double> h;
  for (VertexId v : g.vertexIds()) h[g.degree(v) / 4] += 1.0 / static_cast<double>(g.vertexCount());
  return h;
}

// Half the L1 distance between the two degree histograms: 0 alike, 1 disjoint.
inline double degreeHistogramDistance(const Roadmap& a, const Roadmap& b) {
  auto ha = degreeShares(a), hb = degreeShares(b);
  double d = 0;
  for (const auto& [bucket, share] : ha) d += std::fabs(share - hb[bucket]);
  for (const auto& [bucket, share] : hb)
    if (!ha.contains(bucket)) d += share;
  return d / 2;
}

}  // namespace rsec::test
