#include "common/roadmap_files.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"

namespace rsec::app {

void checkOutputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  for (const auto& out : outputs) {
    checkOutputTarget(out);
    std::error_code ec;
    for (const auto& in : inputs)
      if (std::filesystem::equivalent(out, in, ec))
        throw InputError(out, "", "is also an input of this command: refusing to overwrite it");
  }
}

namespace {
Scenario loadAs(const std::string& c, const Scenario*) { return loadScenario(c); }
RobotScenario loadAs(const std::string& c, const RobotScenario*) { return loadRobotScenario(c); }
}  // namespace

template <class Sc>
Sc scenarioOfRoadmap(const RoadmapInfo& info, const std::string& roadmap_path, const std::optional<std::string>& override) {
  const auto beside = (std::filesystem::path(roadmap_path).parent_path() / info.scenario).string();
  const std::vector<std::string> candidates =
      override ? std::vector{*override} : std::vector{info.scenario, info.scenario_path, beside};
  std::string tried, mismatch;
  for (const auto& c : candidates) {
    if (c.empty() || !std::filesystem::is_regular_file(resolveScenarioPath(c))) continue;
    Sc s = loadAs(c, static_cast<const Sc*>(nullptr));
    if (s.hash == info.scenario_hash) return s;
    mismatch = s.source;
  }
  if (!mismatch.empty())
    throw InputError(roadmap_path, "attribute scenario_hash",
                     "roadmap was built for another scenario than '" + mismatch + "' (or its files changed)");
  for (const auto& c : candidates) tried += (tried.empty() ? "" : ", ") + c;
  throw InputError(roadmap_path, "attribute scenario", "scenario not found (tried " + tried + ")");
}

template Scenario scenarioOfRoadmap(const RoadmapInfo&, const std::string&, const std::optional<std::string>&);
template RobotScenario scenarioOfRoadmap(const RoadmapInfo&, const std::string&, const std::optional<std::string>&);

RoadmapSummary summarize(const RoadmapGraph& g) {
  const double n = static_cast<double>(g.vertexCount());
  return {g.vertexCount(), g.edgeCount(), n > 0 ? 2.0 * static_cast<double>(g.edgeCount()) / n : 0.0};
}

std::optional<double> recordedNumber(const RoadmapInfo& info, const std::string& path, const std::string& key) {
  const auto params = nlohmann::json::parse(info.parameters, nullptr, false);
  if (!params.is_object() || !params.contains(key)) return std::nullopt;
  const auto& value = params[key];
  if (!value.is_number()) throw InputError(path, "attribute parameters: " + key, "is " + value.dump() + ", not a number");
  return value.get<double>();
}

template <class G>
std::optional<double> recordedCompression(const BasicStoredRoadmap<G>& stored, const std::string& path) {
  const auto vertices = recordedNumber(stored.info, path, "input_vertices");
  const auto edges = recordedNumber(stored.info, path, "input_edges");
  if (!vertices || !edges) return isOriginalRoadmap(stored.roadmap) ? std::optional(1.0) : std::nullopt;
  return (stored.roadmap.metric().dimension() * *vertices + 3 * *edges) / roadmapSize(stored.roadmap);
}

template std::optional<double> recordedCompression(const StoredRoadmap&, const std::string&);
template std::optional<double> recordedCompression(const StoredJointRoadmap&, const std::string&);

}  // namespace rsec::app
