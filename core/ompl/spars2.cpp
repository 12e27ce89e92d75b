#include "rsec/core/ompl/spars2.h"

#include <atomic>
#include <cmath>
#include <limits>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>

#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/base/stopwatch.h"

namespace rsec {

namespace ob = ompl::base;

void Spars2Settings::validate() const {
  if (!(stretch > 1.0) || !std::isfinite(stretch)) throw SettingsError("stretch: SPARS2 needs a stretch factor > 1");
  if (!(sparse_delta > 0.0 && sparse_delta <= 1.0)) throw SettingsError("sparse_delta: must be in (0, 1]");
  if (!(dense_delta > 0.0 && dense_delta < sparse_delta))
    throw SettingsError("dense_delta: must be positive and below sparse_delta");
  if (max_failures == 0) throw SettingsError("max_failures: must be at least 1");
  if (max_seconds && !(*max_seconds > 0.0)) throw SettingsError("max_seconds: must be positive");
  if (seed == 0 || seed > std::numeric_limits<std::uint32_t>::max())
    throw SettingsError("seed: OMPL's seed must be in 1 ... 4294967295");
}

namespace {

// SPARStwo whose random generators are all drawn before it runs: each takes
// its seed from OMPL's process-wide generator when constructed (the planner's
// own, the nearest-neighbour structure's at set-up, and the sampler's, which
// SPARStwo would otherwise allocate lazily on its first iteration). So only
// the set-up holds the lock, and SPARS2 jobs can run side by side.
class SeededSpars2 : public ompl::geometric::SPARStwo {
 public:
  using SPARStwo::SPARStwo;
  void drawSampler() { sampler_ = si_->allocValidStateSampler(); }
  unsigned failuresInARow() const { return consecutiveFailures_; }
};

}  // namespace

Roadmap spars2Roadmap(const Scenario& scenario, const Spars2Settings& settings, Spars2Stats* stats,
                      const ProgressFn& progress) {
  settings.validate();
  const Stopwatch clock;
  std::atomic<std::uint64_t> checks{0};
  auto lock = ompl_bridge::reseedOmpl(settings.seed);
  const auto si = ompl_bridge::omplSpaceFor(scenario, &checks);
  SeededSpars2 planner(si);
  planner.setProblemDefinition(std::make_shared<ob::ProblemDefinition>(si));
  planner.setStretchFactor(settings.stretch);
  planner.setSparseDeltaFraction(settings.sparse_delta);
  planner.setDenseDeltaFraction(settings.dense_delta);
  planner.setMaxFailures(settings.max_failures);
  planner.setup();
  planner.drawSampler();
  lock.unlock();
  const ob::PlannerTerminationCondition ptc =
      settings.max_seconds ? ob::timedPlannerTerminationCondition(*settings.max_seconds) : ob::plannerNonTerminatingCondition();
  // SPARStwo asks its condition once a sample: the place to report from,
  // at once and then each second.
  double reported = -1.0;
  const ob::PlannerTerminationCondition reporting([&] {
    if (progress && clock.seconds() >= reported + 1.0) {
      reported = clock.seconds();
      progress(Progress{"SPARS2 sampling", std::stoull(planner.getIterationCount()), 0,
                        std::to_string(planner.milestoneCount()) + " milestones; " +
                            std::to_string(planner.failuresInARow()) + " of " + std::to_string(settings.max_failures) +
                            " failures in a row end it",
                        "samples"});
    }
    return ptc();
  });
  planner.constructRoadmap(reporting, true);
  ob::PlannerData data(si);
  planner.getPlannerData(data);
  if (stats) {
    stats->collision_checks = checks.load();
    stats->iterations = std::stoull(planner.getIterationCount());
    stats->stopped_by_time = settings.max_seconds && ptc();
    stats->seconds = clock.seconds();
  }
  return ompl_bridge::roadmapOf(data, scenario.space);
}

}  // namespace rsec
