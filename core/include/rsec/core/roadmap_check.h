#pragma once
// Independent re-validation of a roadmap: what every stage must leave true.
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/executor.h"
#include "rsec/core/roadmap.h"
#include "rsec/core/scenario.h"

namespace rsec {

struct RoadmapCheckOptions {
  bool geometry = true;              // vertices valid, edges collision-free
  std::optional<double> drift_bound; // absolute; check every vertex against its ancestors
};

// Problems found, one line each (empty: all good): self-loops, duplicate or
// one-sided edges, weights that differ from distances, ancestors that are not
// a partition of the originals, invalid vertices, blocked edges, drift.
std::vector<std::string> checkRoadmap(const Scenario& scenario, const Roadmap& g, const Executor& executor,
                                      const RoadmapCheckOptions& options = {});

// Connected components (union-find over the edges).
std::size_t componentCount(const Roadmap& g);
// The roadmap without every vertex outside its largest connected component
// (the first such, by representative, when several are as large).
Roadmap largestComponent(const Roadmap& g);

}  // namespace rsec
