#pragma once
// What several commands share: settings as JSON, loading a roadmap with the
// scenario it was built for, and the stages run with a progress printer.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "evaluation.h"
#include "prm_star.h"
#include "roadmap_h5.h"
#include "rsec.h"
#include "scenario.h"

namespace rsec::app {

nlohmann::json toJson(const PrmSettings& s);
nlohmann::json toJson(const RsecSettings& s);

// What a roadmap file records of the scenario and the stage that made it.
RoadmapInfo roadmapInfo(const std::string& scenario_as_given, const Scenario& scenario, const std::string& generator,
                        const std::string& parameters, std::uint64_t seed);

// Loads the scenario a stored roadmap was made for (or `override`): as the
// user gave it, else its recorded absolute path, else the given path taken
// relative to the roadmap's directory; the first whose files hash as the
// roadmap records. InputError naming what was tried otherwise.
Scenario scenarioOf(const StoredRoadmap& stored, const std::string& roadmap_path,
                    const std::optional<std::string>& override = std::nullopt);

// Before any work: every output can be written as a file (checkOutputTarget)
// and none of them is one of the inputs. InputError otherwise.
void checkOutputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

nlohmann::json toJson(const RoadmapEvaluation& e);
nlohmann::json toJson(const Comparison& c);

struct RoadmapSummary {
  std::size_t vertices, edges;
  double average_degree;
};
RoadmapSummary summarize(const Roadmap& g);

}  // namespace rsec::app
