#pragma once
// The SPARS2 baseline: OMPL's own SPARStwo (Dobson and Bekris, "Sparse
// roadmap spanners for asymptotically near-optimal motion planning", IJRR
// 2014) run on an rsec scenario. It grows a sparse roadmap from its own
// samples, so it reads no input roadmap; its vertices are its own originals.
// Checks are OMPL's (the scenario's world as validity checker, OMPL's
// discrete motion validator at our resolution), so its edges pass
// `rsec roadmap check`. Library rsec_core_ompl: rsec::core does not link OMPL.
#include <cstdint>
#include <optional>

#include "rsec/core/base/progress.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

struct Spars2Settings {
  double stretch = 3.0;        // t > 1: paths within t of the optimum (asymptotically); OMPL's default
  double sparse_delta = 0.25;  // visibility range, a share of the space's maximum extent; OMPL's default
  double dense_delta = 0.001;  // interface range, a share of the maximum extent; OMPL's default
  unsigned max_failures = 1000;  // stop after this many samples in a row add nothing (deterministic)
  std::optional<double> max_seconds;  // also stop after this long (the roadmap then depends on timing)
  std::uint64_t seed = 1;      // OMPL's process-wide seed, 1 ... 2^32 - 1
  void validate() const;       // throws SettingsError naming the field
};

struct Spars2Stats {
  std::uint64_t collision_checks = 0;  // state validity checks OMPL made
  std::uint64_t iterations = 0;        // samples drawn
  double seconds = 0;
  bool stopped_by_time = false;        // max_seconds ended it before max_failures did

  // Named as job files have recorded them.
  template <class F>
  void forEachFigure(F&& f) const {
    f("spars2_samples", iterations), f("spars2_stopped_by_time", stopped_by_time);
  }
};

// Deterministic for a seed unless max_seconds stops it, also when several
// run at once: OMPL's seed is process-wide, so their set-ups take turns.
// `progress` hears of the samples drawn and the failures in a row, about once a second.
Roadmap spars2Roadmap(const Scenario& scenario, const Spars2Settings& settings, Spars2Stats* stats = nullptr,
                      const ProgressFn& progress = {});

}  // namespace rsec
