#pragma once
// The stages that follow any contracting method (method.h), with parameters
// of their own that every such method takes.
//
// The global stretch repair (core/contraction/stretch_repair.h): afterwards every two
// remaining vertices are joined within repair_stretch times their distance
// through the roadmap the contraction started from. The stretch guard acts
// inside the contraction loop, on each contraction, so it is a parameter of
// the loop that every contracting method shares (contraction/contraction_params.h).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/base/progress.h"
#include "rsec/core/world/scenario.h"
#include "rsec/sparsify/figures.h"
#include "rsec/sparsify/param.h"

namespace rsec::sparsify {

struct StageSettings {
  // The global bound (>= 1; none: no repair).
  std::optional<double> repair_stretch;
  // With it: training queries (drawTrainingQueries from the method's seed) held to the same bound.
  std::size_t repair_queries = 0;

  bool any() const { return repair_stretch.has_value(); }
  void validate() const;  // SettingsError naming the field
};

const std::vector<ParamOf<StageSettings>>& stageParams();

// What the stages did, for the run's result.
struct StageOutcome {
  Figures figures;  // a part per stage that ran
  std::uint64_t collision_checks = 0;
};

// The stages on `sparse`, contracted from `reference`; `seed` draws the
// training queries. Sc: Scenario or RobotScenario.
template <class Sc>
typename Sc::Roadmap runStages(const StageSettings& settings, const Sc& scenario,
                               const typename Sc::Roadmap& reference, typename Sc::Roadmap sparse,
                               const Executor& executor, const ProgressFn& progress, std::uint64_t seed,
                               StageOutcome& outcome);

}  // namespace rsec::sparsify
