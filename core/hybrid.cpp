#include "rsec/core/hybrid.h"

#include "rsec/core/settings_error.h"
#include "rsec/core/spanner.h"

namespace rsec {

void HybridSettings::validate() const {
  RsecSettings::validate();
  if (spanner_k < 1) throw SettingsError("spanner_k: must be at least 1");
}

Hybrid::Hybrid(const Scenario& scenario, HybridSettings settings, const Executor& executor)
    : scenario_(scenario), settings_(settings), executor_(executor) {
  settings_.validate();
}

Roadmap Hybrid::run(const Roadmap& g, const ProgressFn& progress, const AttemptObserver& observe) {
  Roadmap spanner = baswanaSenSpanner(g, {settings_.spanner_k, settings_.seed});
  spanner_edges_ = spanner.edgeCount();
  Rsec rsec(scenario_, settings_, executor_);
  Roadmap out = rsec.run(std::move(spanner), progress, observe);
  stats_ = rsec.stats();
  return out;
}

}  // namespace rsec
