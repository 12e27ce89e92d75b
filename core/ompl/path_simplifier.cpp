#include "rsec/core/path_simplifier.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "rsec/core/ompl_bridge.h"

namespace rsec {

std::vector<State> simplifyPath(const Scenario& scenario, const std::vector<State>& path, std::uint64_t seed) {
  if (path.size() <= 2) return path;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // not its notes on repaired smoothing
  // Held throughout: besides the simplifier's own generator, a smoothing that
  // leaves the path invalid is repaired (PathGeometric::checkAndRepair) by a
  // state sampler drawn then, and setting up a space information draws
  // generators too: another thread doing either would take its seed.
  const auto lock = ompl_bridge::reseedOmpl(seed ? seed : 1);
  // Its own space information: OMPL's motion validator counts without atomics.
  const auto si = ompl_bridge::omplSpaceFor(scenario);
  ompl::geometric::PathGeometric p(si);
  for (const State& s : path) {
    ompl::base::ScopedState<> o(si);
    ompl_bridge::toOmpl(s, o.get());
    p.append(o.get());
  }
  ompl::geometric::PathSimplifier(si).simplifyMax(p);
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
