#pragma once
// Settings, spanner parameters, evaluations and comparisons as the JSON that
// roadmap files (`parameters`), job files and `evaluate --json` record
// (docs/FORMAT.md). One converter per type, shared by every command.
#include <nlohmann/json.hpp>
#include <string>

#include "rsec/core/attempt_profile.h"
#include "rsec/core/evaluation.h"
#include "rsec/core/prm_star.h"
#include "rsec/core/rsec_settings.h"
#include "rsec/core/spanner.h"
#include "rsec/core/spars2.h"

namespace rsec::app {

nlohmann::json toJson(const PrmSettings& s);
nlohmann::json toJson(const RsecSettings& s);
nlohmann::json toJson(const Spars2Settings& s);
// `method` is spanner or greedy_spanner.
nlohmann::json spannerParameters(const std::string& method, const SpannerSettings& s);
nlohmann::json toJson(const RoadmapEvaluation& e);
nlohmann::json toJson(const Comparison& c);
// `g`: the roadmap the attempts ended with (for the edges never contracted).
nlohmann::json toJson(const AttemptProfile& p, const Roadmap& g);

}  // namespace rsec::app
