#include "rsec/core/path_simplifier.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "rsec/core/ompl_bridge.h"

namespace rsec {

std::vector<State> simplifyPath(const Scenario& scenario, const std::vector<State>& path, std::uint64_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // not its notes on repaired smoothing
  // Its own space information: OMPL's motion validator counts without atomics.
  const auto si = ompl_bridge::omplSpaceFor(scenario);
  ompl::geometric::PathGeometric p(si);
  for (const State& s : path) {
    ompl::base::ScopedState<> o(si);
    ompl_bridge::toOmpl(s, o.get());
    p.append(o.get());
  }
  std::unique_ptr<ompl::geometric::PathSimplifier> simplifier;
  {
    const auto lock = ompl_bridge::reseedOmpl(seed ? seed : 1);  // its generator is drawn here
    simplifier = std::make_unique<ompl::geometric::PathSimplifier>(si);
  }
  if (p.getStateCount() > 2) simplifier->simplifyMax(p);
  std::vector<State> out;
  for (const auto* s : p.getStates()) {
    State st = ompl_bridge::fromOmpl(s);
    st.q.normalize();
    out.push_back(st);
  }
  return out;
}

PathRefiner simplifyingRefiner(const Scenario& scenario, std::uint64_t seed) {
  return [&scenario, seed](const std::vector<State>& path, std::size_t i) { return simplifyPath(scenario, path, seed + i); };
}

}  // namespace rsec
