#include "rsec/sparsify/stages.h"

#include "rsec/core/base/settings_error.h"
#include "rsec/core/contraction/stretch_repair.h"

namespace rsec::sparsify {

void StageSettings::validate() const {
  if (repair_stretch) StretchRepairSettings{.stretch = *repair_stretch}.validate();
  if (repair_queries && !repair_stretch)
    throw SettingsError("repair_queries: needs repair_stretch, the bound they are held to");
}

const std::vector<ParamOf<StageSettings>>& stageParams() {
  static const std::vector<ParamOf<StageSettings>> params{
      param<StageSettings, &StageSettings::repair_stretch>(
          "repair_stretch", "A global stretch bound as a final stage: afterwards every two remaining vertices are "
                            "joined within this times their distance through the original roadmap, by their direct "
                            "motion when valid, else by original vertices brought back along that path (default: "
                            "none)")
          .within(Range::atLeast(1)),
      param<StageSettings, &StageSettings::repair_queries>(
          "repair_queries", "With repair_stretch: this many training queries (random pairs from the seed, a stream "
                            "independent of the evaluation's queries) are held to the same bound afterwards, each "
                            "beyond it getting its original path's vertices back (short queries, which vertex pairs "
                            "do not bound; default: 0)")
          .recordedWhen([](const StageSettings& s) { return s.repair_queries > 0; })};
  return params;
}

template <class Sc>
typename Sc::Roadmap runStages(const StageSettings& settings, const Sc& scenario,
                               const typename Sc::Roadmap& reference, typename Sc::Roadmap sparse,
                               const Executor& executor, const ProgressFn& progress, std::uint64_t seed,
                               StageOutcome& outcome) {
  if (!settings.repair_stretch) return sparse;
  if (progress) progress(Progress{"repairing stretch", 0, 0, "every pair of remaining vertices"});
  const StretchRepairSettings repair{
      .stretch = *settings.repair_stretch, .training_queries = settings.repair_queries, .seed = seed};
  StretchRepairStats stats;
  sparse = repairStretch(scenario, reference, std::move(sparse), executor, repair, &stats);
  outcome.figures.parts.emplace_back("repair", figuresOf(stats));
  outcome.collision_checks += stats.collision_checks;
  return sparse;
}

template Roadmap runStages(const StageSettings&, const Scenario&, const Roadmap&, Roadmap, const Executor&,
                           const ProgressFn&, std::uint64_t, StageOutcome&);
template JointRoadmap runStages(const StageSettings&, const RobotScenario&, const JointRoadmap&, JointRoadmap,
                                const Executor&, const ProgressFn&, std::uint64_t, StageOutcome&);

}  // namespace rsec::sparsify
