#pragma once
// What commands do around roadmap files: check outputs before the work,
// record where a roadmap came from, find the scenario it was made for, and
// summarise it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/base/settings_error.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/world/scenario.h"
#include "rsec/io/errors.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"
#include "rsec/sparsify/method.h"

namespace rsec::app {

// Before any work: every output can be written as a file (checkOutputTarget),
// no two are the same file and none of them is one of the inputs (roadmaps,
// and a scenario's files once it is loaded: Scenario::files). InputError otherwise.
void checkOutputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

// The roadmap `source` holds, refused for its first defect (naming it, how
// many there are and that `drop_option` leaves them out: InputError), or
// with `drop` left without them.
template <class G>
G screened(const std::string& source, const G& g, const RoadmapDefects& d, bool drop, const std::string& drop_option) {
  if (d.empty() || drop) return d.empty() ? g : withoutDefects(g, d);
  const auto first = [&](const auto& list, const std::string& what) {
    throw InputError(source, "", what + " (" + std::to_string(list.size()) + " such; " + drop_option + " leaves them out)");
  };
  if (!d.out_of_bounds.empty())
    first(d.out_of_bounds, "vertex " + std::to_string(d.out_of_bounds[0]) + " lies outside the scenario's bounds");
  if (!d.in_collision.empty()) first(d.in_collision, "vertex " + std::to_string(d.in_collision[0]) + " is in collision");
  const auto [u, v] = d.blocked_edges[0];
  first(d.blocked_edges, "the motion of edge (" + std::to_string(u) + ", " + std::to_string(v) + ") is in collision");
  return g;
}

// Before any work: the sparse roadmap was made in the original's scenario
// (the same files, by the recorded hash). InputError naming the sparse file otherwise.
void requireSameScenario(const RoadmapInfo& original, const std::string& original_file, const RoadmapInfo& sparse,
                         const std::string& sparse_file);

// What a roadmap file records of the scenario and the stage that made it.
// Sc: Scenario or RobotScenario.
template <class Sc>
RoadmapInfo roadmapInfo(const std::string& scenario_as_given, const Sc& scenario, const std::string& generator,
                        const std::string& parameters, std::uint64_t seed) {
  return {scenario_as_given, scenario.hash, generator, parameters, seed, rsecVersion(),
          std::filesystem::absolute(scenario.source).lexically_normal().string()};
}

// What the file of a sparsified roadmap records: the method's settings and
// facts, and where its input came from (`input_path`, its info and size).
// Sc: Scenario or RobotScenario; `facts`: the run's (sparsify::Result::facts).
template <class Sc>
RoadmapInfo sparsifiedInfo(const std::string& input_path, const RoadmapInfo& input, std::size_t input_vertices,
                           std::size_t input_edges, const Sc& scenario, const sparsify::Settings& s,
                           const nlohmann::json& facts) {
  nlohmann::json params = s.method().toJson(s);
  params.update(facts);
  params["input"] = input_path;
  params["input_generator"] = input.generator;
  params["input_vertices"] = input_vertices;  // for `rsec roadmap info`'s compression
  params["input_edges"] = input_edges;
  const std::uint64_t seed = params.value("seed", std::uint64_t{0});
  return roadmapInfo(input.scenario, scenario, s.method().name(), params.dump(), seed);
}

// Loads the scenario a stored roadmap was made for (or `override`): as the
// user gave it, else its recorded absolute path, else the given path taken
// relative to the roadmap's directory; the first whose files hash as the
// roadmap records. InputError naming what was tried otherwise.
// Sc: Scenario or RobotScenario.
template <class Sc>
Sc scenarioOfRoadmap(const RoadmapInfo& info, const std::string& roadmap_path,
                     const std::optional<std::string>& override = std::nullopt);
inline Scenario scenarioOfRoadmap(const StoredRoadmap& stored, const std::string& roadmap_path,
                                  const std::optional<std::string>& override = std::nullopt) {
  return scenarioOfRoadmap<Scenario>(stored.info, roadmap_path, override);
}

// Calls use(scenario, stored) on the file's roadmap, of the kind its state
// space names (SE3: a Scenario; R<n>: a RobotScenario, in whose joints it
// loads), with the scenario scenarioOfRoadmap finds.
// A roadmap file of the scenario's kind (a robot's loads in its joints); an
// InputError naming the file's state space when it is of the other kind.
inline StoredRoadmap loadStoredRoadmap(const std::string& path, const Scenario&) { return loadRoadmap(path); }
inline StoredJointRoadmap loadStoredRoadmap(const std::string& path, const RobotScenario& s) {
  return loadJointRoadmap(path, s.space);
}

template <class Use>
decltype(auto) withStoredRoadmap(const std::string& path, const std::optional<std::string>& override, Use&& use) {
  const RoadmapHeader header = loadRoadmapHeader(path);
  if (header.isRobot()) {
    const auto scenario = scenarioOfRoadmap<RobotScenario>(header.info, path, override);
    return use(scenario, loadStoredRoadmap(path, scenario));
  }
  const auto scenario = scenarioOfRoadmap<Scenario>(header.info, path, override);
  return use(scenario, loadStoredRoadmap(path, scenario));
}

// Calls use(scene, stored) with the file's roadmap in another scene of the
// same robot: `scene` as given, without the hash check (a robot's roadmap
// must still load in the scene's joints), its start and goal not required
// valid; for a robot, `planning_scene` (a MoveIt scene) stands in for the
// .cfg's own when given. An InputError naming the scene when it is of the
// other kind than the roadmap.
template <class Use>
decltype(auto) withRoadmapInScene(const std::string& path, const std::string& scene,
                                  const std::optional<std::string>& planning_scene, Use&& use) {
  const RoadmapHeader header = loadRoadmapHeader(path);
  if (header.isRobot() != isRobotScenario(scene))
    throw InputError(scene, header.isRobot() ? "urdf" : "robot",
                     std::string("is a ") + (header.isRobot() ? "rigid body's" : "robot's") + " scenario; " + path +
                         " is a " + (header.isRobot() ? "robot's" : "rigid body's") + " roadmap");
  if (header.isRobot()) {
    const auto s = loadRobotScenario(scene, EndpointCheck::Skip, nullptr, {planning_scene.value_or(""), ""});
    return use(s, loadStoredRoadmap(path, s));
  }
  if (planning_scene) throw SettingsError("--scene: a MoveIt planning scene is a robot's; " + path + " is a rigid body's roadmap");
  const auto s = loadScenario(scene, EndpointCheck::Skip);
  return use(s, loadStoredRoadmap(path, s));
}

// The number the file's `parameters` attribute records under `key`; nothing
// when it records none. An InputError naming the file (`path`), the attribute
// and the key when the value is there but not a number.
std::optional<double> recordedNumber(const RoadmapInfo& info, const std::string& path, const std::string& key);

// How many vertices a query's ends join on this roadmap: what a revalidated
// roadmap records (its input's k, so that it answers as the input planned in
// lazily), else PRM*'s k for its size.
template <class G>
unsigned queryK(const BasicStoredRoadmap<G>& stored, const std::string& path) {
  const auto recorded = recordedNumber(stored.info, path, "query_k");
  return recorded ? static_cast<unsigned>(*recorded)
                  : prmStarK(stored.roadmap.vertexCount(), stored.roadmap.metric().dimension());
}

// What the file of a revalidated roadmap records (generator `revalidate`):
// its input, the input's k for queries (queryK), and what the scene took
// (`revalidation`: json_records' converter). Sc: Scenario or RobotScenario.
template <class Sc, class G>
RoadmapInfo revalidatedInfo(const std::string& input_path, const BasicStoredRoadmap<G>& input,
                            const std::string& scene_as_given, const Sc& scene, bool repair, double seconds,
                            const nlohmann::json& figures) {
  const nlohmann::json params{{"input", input_path},
                              {"input_generator", input.info.generator},
                              {"input_scenario", input.info.scenario},
                              {"input_vertices", input.roadmap.vertexCount()},
                              {"input_edges", input.roadmap.edgeCount()},
                              {"query_k", queryK(input, input_path)},
                              {"repair", repair},
                              {"seconds", seconds},
                              {"revalidation", figures}};
  return roadmapInfo(scene_as_given, scene, "revalidate", params.dump(), input.info.seed);
}


// size(input) / size(this) from the sizes a sparsifier records of its input
// (SPARS2 too, though it makes its own vertices); else 1 for an original
// roadmap (isOriginalRoadmap), nothing for any other. G: Roadmap or JointRoadmap.
template <class G>
std::optional<double> recordedCompression(const BasicStoredRoadmap<G>& stored, const std::string& path);

struct RoadmapSummary {
  std::size_t vertices, edges;
  double average_degree;
};
RoadmapSummary summarize(const RoadmapGraph& g);

}  // namespace rsec::app
