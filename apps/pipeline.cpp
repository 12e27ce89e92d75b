#include "pipeline.h"

#include <charconv>
#include <filesystem>

#include "atomic_file.h"
#include "commands.h"
#include "errors.h"
#include "scenario_file.h"

namespace rsec::app {

const CLI::Validator& wholeNumber() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size())
          return "'" + s + "' is not a whole number from 0 to 18446744073709551615";
        return {};
      },
      "");
  return v;
}

void checkOutputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  for (const auto& out : outputs) {
    checkOutputTarget(out);
    std::error_code ec;
    for (const auto& in : inputs)
      if (std::filesystem::equivalent(out, in, ec))
        throw InputError(out, "", "is also an input of this command: refusing to overwrite it");
  }
}

void addCertificatesOption(CLI::App& cmd, CertificateMode& mode) {
  cmd.add_option_function<std::string>(
         "--certificates", [&mode](const std::string& s) { mode = parseCertificateMode(s); },
                 "Safety certificates: skip motion states that a known clearance proves valid (the same answers, "
                 "fewer collision checks). auto: on where a distance query is cheap enough on this scenario")
      ->check(CLI::IsMember(certificateModeNames()))
      ->default_str(toString(mode));
}

nlohmann::json toJson(const PrmSettings& s) {
  nlohmann::json j{{"vertices", s.vertices}, {"seed", s.seed}};
  if (s.radius) j["radius"] = *s.radius;
  else j["k"] = s.effectiveK();
  return j;
}

nlohmann::json toJson(const RsecSettings& s) {
  nlohmann::json j{{"method", "rsec"},
                   {"drift", s.drift},
                   {"point", toString(s.point)},
                   {"heuristic", toString(s.heuristic)},
                   {"reinsert", s.reinsert},
                   {"seed", s.seed}};
  if (s.target_compression) j["target_compression"] = *s.target_compression;
  if (s.max_seconds) j["max_seconds"] = *s.max_seconds;
  return j;
}

nlohmann::json toJson(const RoadmapEvaluation& e) {
  return {{"vertices", e.vertices},         {"edges", e.edges},
          {"size", e.size},                 {"answered_share", e.answered_share},
          {"connectivity", e.connectivity}, {"mean_query_seconds", e.mean_query_seconds},
          {"collision_checks", e.checks.collision}, {"distance_queries", e.checks.distance}};
}

nlohmann::json toJson(const Comparison& c) {
  return {{"path_degradation", c.path_degradation}, {"mean_query_ratio", c.mean_query_ratio},
          {"worst_query_ratio", c.worst_query_ratio}, {"common_answered", c.common_answered},
          {"compression", c.compression},           {"vertex_share", c.vertex_share},
          {"edge_share", c.edge_share}};
}

RoadmapInfo roadmapInfo(const std::string& scenario_as_given, const Scenario& scenario, const std::string& generator,
                        const std::string& parameters, std::uint64_t seed) {
  return {scenario_as_given, scenario.hash, generator, parameters, seed, RSEC_VERSION,
          std::filesystem::absolute(scenario.source).lexically_normal().string()};
}

Scenario scenarioOf(const StoredRoadmap& stored, const std::string& roadmap_path,
                    const std::optional<std::string>& override) {
  const RoadmapInfo& info = stored.info;
  const auto beside = (std::filesystem::path(roadmap_path).parent_path() / info.scenario).string();
  const std::vector<std::string> candidates =
      override ? std::vector{*override} : std::vector{info.scenario, info.scenario_path, beside};
  std::string tried, mismatch;
  for (const auto& c : candidates) {
    if (c.empty() || !std::filesystem::is_regular_file(resolveScenarioPath(c))) continue;
    Scenario s = loadScenario(c);
    if (s.hash == info.scenario_hash) return s;
    mismatch = s.source;
  }
  if (!mismatch.empty())
    throw InputError(roadmap_path, "attribute scenario_hash",
                     "roadmap was built for another scenario than '" + mismatch + "' (or its files changed)");
  for (const auto& c : candidates) tried += (tried.empty() ? "" : ", ") + c;
  throw InputError(roadmap_path, "attribute scenario", "scenario not found (tried " + tried + ")");
}

RoadmapSummary summarize(const Roadmap& g) {
  const double n = static_cast<double>(g.vertexCount());
  return {g.vertexCount(), g.edgeCount(), n > 0 ? 2.0 * static_cast<double>(g.edgeCount()) / n : 0.0};
}

}  // namespace rsec::app
