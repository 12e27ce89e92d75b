#pragma once
// The global stretch repair (core/contraction/stretch_repair.h) on a stored contraction,
// for `rsec repair` and Python's rsec.repair: what `sparsify
// --repair-stretch` gives, without contracting again.
#include <string>

#include "rsec/core/base/executor.h"
#include "rsec/core/base/progress.h"
#include "rsec/core/world/scenario.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/sparsify/stages.h"

namespace rsec::app {

template <class G>
struct BasicRepairedRoadmap {
  BasicStoredRoadmap<G> stored;  // the sparse roadmap's provenance, its parameters with repair_stretch (and repair_queries)
  sparsify::Figures stats;  // the repair stage's
};
using RepairedRoadmap = BasicRepairedRoadmap<Roadmap>;

// `sparse` must be a contraction of `original` by a method whose stages
// measure against its input (rsec or relaxed, sparsify/stages.h), not repaired
// yet (InputError naming the file, by the given name, and the attribute
// otherwise): then the repair is the one sparsify would have run, with the
// contraction's seed: sparsify's repair stage. SettingsError for a stretch
// below 1. Sc: Scenario or RobotScenario.
template <class Sc>
BasicRepairedRoadmap<typename Sc::Roadmap> repairStored(const BasicStoredRoadmap<typename Sc::Roadmap>& original,
                                                        const std::string& original_name,
                                                        BasicStoredRoadmap<typename Sc::Roadmap> sparse,
                                                        const std::string& sparse_name, const Sc& scenario,
                                                        const Executor& executor, double stretch,
                                                        std::size_t training_queries = 0,
                                                        const ProgressFn& progress = {});

}  // namespace rsec::app
