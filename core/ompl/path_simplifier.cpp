#include "rsec/core/ompl/path_simplifier.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "rsec/core/ompl/ompl_bridge.h"

namespace rsec {

template <class Sc>
std::vector<typename Sc::State> simplifyPath(const Sc& scenario, const std::vector<typename Sc::State>& path,
                                             std::uint64_t seed, std::atomic<std::uint64_t>* checks) {
  if (path.size() <= 2) return path;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // not its notes on repaired smoothing
  // Held throughout: besides the simplifier's own generator, a smoothing that
  // leaves the path invalid is repaired (PathGeometric::checkAndRepair) by a
  // state sampler drawn then, and setting up a space information draws
  // generators too: another thread doing either would take its seed.
  const auto lock = ompl_bridge::reseedOmpl(seed ? seed : 1);
  // Its own space information: OMPL's motion validator counts without atomics.
  const auto si = ompl_bridge::omplSpaceFor(scenario, checks);
  ompl::geometric::PathGeometric p(si);
  for (const auto& s : path) {
    ompl::base::ScopedState<> o(si);
    ompl_bridge::toOmpl(s, o.get());
    p.append(o.get());
  }
  ompl::geometric::PathSimplifier(si).simplifyMax(p);
  std::vector<typename Sc::State> out;
  for (const auto* s : p.getStates()) out.push_back(ompl_bridge::normalized(ompl_bridge::fromOmpl(s, scenario.space)));
  return out;
}

template <class Sc>
BasicPathRefiner<typename Sc::State> simplifyingRefiner(const Sc& scenario, std::uint64_t seed) {
  return [&scenario, seed](const std::vector<typename Sc::State>& path, std::size_t i) {
    return simplifyPath(scenario, path, seed + i);
  };
}

#define RSEC_PATH_SIMPLIFIER(Sc)                                                                                 \
  template std::vector<Sc::State> simplifyPath(const Sc&, const std::vector<Sc::State>&, std::uint64_t,           \
                                              std::atomic<std::uint64_t>*);                                      \
  template BasicPathRefiner<Sc::State> simplifyingRefiner(const Sc&, std::uint64_t);
RSEC_PATH_SIMPLIFIER(Scenario)
RSEC_PATH_SIMPLIFIER(RobotScenario)
#undef RSEC_PATH_SIMPLIFIER

}  // namespace rsec
