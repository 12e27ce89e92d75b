#include "rsec/core/ompl/ompl_prm_star.h"

#include <atomic>
#include <limits>

#include <ompl/geometric/planners/prm/PRM.h>

#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/base/stopwatch.h"

namespace rsec {

namespace ob = ompl::base;

void OmplPrmStarSettings::validate() const {
  if (vertices < 2) throw SettingsError("vertices: at least 2");
  if (seed == 0 || seed > std::numeric_limits<std::uint32_t>::max())
    throw SettingsError("seed: OMPL's seed must be in 1 ... 4294967295");
  if (growth_checks == 0) throw SettingsError("growth_checks: at least 1");
  if (expansion_checks == 0) throw SettingsError("expansion_checks: at least 1");
  if (k && *k == 0) throw SettingsError("k: at least 1");
}

namespace {

// OMPL's PRM (PRMstar's k(n) when `star`) whose random generators are all
// drawn before it runs (the samplers OMPL would allocate lazily), under the
// process-wide seed's lock; its roadmap read from the planner's own graph,
// since PlannerData leaves out milestones without an edge.
template <class Space>
class SeededPrm : public ompl::geometric::PRM {
 public:
  SeededPrm(const ob::SpaceInformationPtr& si, bool star, const Space& space) : PRM(si, star), space_(space) {}
  void drawSamplers() {
    sampler_ = si_->allocValidStateSampler();
    simpleSampler_ = si_->allocStateSampler();
  }
  BasicRoadmap<typename Space::Metric> roadmap() const {
    BasicRoadmap<typename Space::Metric> g(space_.metric());
    for (auto v : boost::make_iterator_range(boost::vertices(g_)))
      g.addVertex(ompl_bridge::normalized(ompl_bridge::fromOmpl(stateProperty_[v], space_)));
    for (auto e : boost::make_iterator_range(boost::edges(g_)))
      g.addEdge(static_cast<VertexId>(boost::source(e, g_)), static_cast<VertexId>(boost::target(e, g_)));
    return g;
  }

 private:
  const Space& space_;
};

}  // namespace

template <class Sc>
typename Sc::Roadmap omplPrmStarRoadmap(const Sc& scenario, const OmplPrmStarSettings& settings, OmplPrmStarStats* stats,
                                        const ProgressFn& progress) {
  settings.validate();
  const Stopwatch clock;
  std::atomic<std::uint64_t> checks{0};
  auto lock = ompl_bridge::reseedOmpl(settings.seed);
  const auto si = ompl_bridge::omplSpaceFor(scenario, &checks);
  SeededPrm planner(si, !settings.k, scenario.space);
  if (settings.k) planner.setMaxNearestNeighbors(*settings.k);
  planner.setProblemDefinition(std::make_shared<ob::ProblemDefinition>(si));
  planner.setup();
  planner.drawSamplers();
  lock.unlock();
  const ob::PlannerTerminationCondition full([&] { return planner.milestoneCount() >= settings.vertices; });
  // solve()'s rhythm (PRM.cpp, magic::ROADMAP_BUILD_TIME), or its budget in checks.
  const auto phase = [&](std::uint64_t budget, double seconds) {
    if (settings.timed) return ob::plannerOrTerminationCondition(full, ob::timedPlannerTerminationCondition(seconds));
    const std::uint64_t until = checks.load() + budget;
    return ob::plannerOrTerminationCondition(full, ob::PlannerTerminationCondition([&, until] { return checks.load() >= until; }));
  };
  OmplPrmStarStats st;
  const auto counted = [&](std::uint64_t& part, auto&& run) {
    const std::uint64_t before = checks.load();
    run();
    part += checks.load() - before;
  };
  while (!full()) {
    counted(st.growth_checks, [&] { planner.growRoadmap(settings.expand ? phase(settings.growth_checks, 0.4) : full); });
    if (full()) break;
    const std::size_t before = planner.milestoneCount();
    counted(st.expansion_checks, [&] { planner.expandRoadmap(phase(settings.expansion_checks, 0.2)); });
    st.expanded_vertices += planner.milestoneCount() - before;
    if (progress) progress(Progress{"OMPL's PRMstar", planner.milestoneCount(), settings.vertices, {}, "milestones"});
  }
  st.collision_checks = checks.load(), st.seconds = clock.seconds();
  if (stats) *stats = st;
  return planner.roadmap();
}

template Roadmap omplPrmStarRoadmap(const Scenario&, const OmplPrmStarSettings&, OmplPrmStarStats*, const ProgressFn&);
template JointRoadmap omplPrmStarRoadmap(const RobotScenario&, const OmplPrmStarSettings&, OmplPrmStarStats*,
                                         const ProgressFn&);

}  // namespace rsec
