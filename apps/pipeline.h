#pragma once
// What several commands share: settings as JSON, loading a roadmap with the
// scenario it was built for, and the stages run with a progress printer.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "evaluation.h"
#include "prm_star.h"
#include "roadmap_h5.h"
#include "rsec.h"
#include "scenario.h"

namespace rsec::app {

nlohmann::json toJson(const PrmSettings& s);
nlohmann::json toJson(const RsecSettings& s);

// Loads the scenario a stored roadmap names (or `override`), refusing a
// scenario whose files hash differently from the roadmap's.
Scenario scenarioOf(const StoredRoadmap& stored, const std::string& roadmap_path,
                    const std::optional<std::string>& override = std::nullopt);

nlohmann::json toJson(const RoadmapEvaluation& e);
nlohmann::json toJson(const Comparison& c);

struct RoadmapSummary {
  std::size_t vertices, edges;
  double average_degree;
};
RoadmapSummary summarize(const Roadmap& g);

}  // namespace rsec::app
