#include "common/roadmap_files.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"

namespace rsec::app {

void checkOutputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  const auto same = [](const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) || fs::equivalent(a, b, ec);
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& out = outputs[i];
    checkOutputTarget(out);
    for (std::size_t k = 0; k < i; ++k)
      if (same(out, outputs[k])) throw InputError(out, "", "given for two outputs of this command: one would overwrite the other");
    for (const auto& in : inputs)
      if (same(out, in)) throw InputError(out, "", "is also an input of this command (" + in + "): refusing to overwrite it");
  }
}

namespace {
Scenario loadAs(const std::string& c, const Scenario*) { return loadScenario(c); }
RobotScenario loadAs(const std::string& c, const RobotScenario*) { return loadRobotScenario(c); }
}  // namespace

template <class Sc>
Sc scenarioOfRoadmap(const RoadmapInfo& info, const std::string& roadmap_path, const std::optional<std::string>& override) {
  const auto beside = (std::filesystem::path(roadmap_path).parent_path() / info.scenario).string();
  std::vector<std::string> candidates;  // each file once, however it is named
  std::vector<std::filesystem::path> seen;
  for (const auto& c : override ? std::vector{*override} : std::vector{info.scenario, info.scenario_path, beside}) {
    if (c.empty()) continue;
    std::error_code ec;
    const auto file = std::filesystem::weakly_canonical(resolveScenarioPath(c), ec);
    if (std::find(seen.begin(), seen.end(), file) != seen.end()) continue;
    seen.push_back(file);
    candidates.push_back(c);
  }
  std::string tried, mismatch;
  for (const auto& c : candidates) {
    if (!std::filesystem::is_regular_file(resolveScenarioPath(c))) continue;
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

void requireSameScenario(const RoadmapInfo& original, const std::string& original_file, const RoadmapInfo& sparse,
                         const std::string& sparse_file) {
  if (sparse.scenario_hash != original.scenario_hash)
    throw InputError(sparse_file, "attribute scenario_hash",
                     "built for another scenario than " + original_file + " ('" + sparse.scenario + "' vs '" +
                         original.scenario + "'): refusing to compare");
}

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
