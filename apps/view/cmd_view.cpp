// rsec view: a scenario and roadmaps as one self-contained 3D page.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "common/commands.h"
#include "common/roadmap_files.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/io/read_file.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"
#include "view/view_page.h"
#include "view/view_scene.h"

namespace rsec::app {

namespace {

struct Options {
  std::string scenario, output, three_js = RSEC_THREE_JS;
  std::vector<std::string> roadmaps;
};

std::string readThreeJs(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw InputError(path, "", "three.js not found (Debian: apt install libjs-three; or give --three-js FILE)");
  return readFile(path);
}

// Each roadmap, checked to be the scenario's, with its answer to the query.
template <class Sc>
void addRoadmaps(const Options& o, const Sc& scenario, ViewScene& scene) {
  const TbbExecutor executor;
  for (const auto& path : o.roadmaps) {
    const auto stored = loadStoredRoadmap(path, scenario);
    if (stored.info.scenario_hash != scenario.hash)
      throw InputError(path, "scenario_hash", "made for another scenario than " + o.scenario);
    const BasicRoadmapQuerier<Sc> querier(scenario, stored.roadmap, executor);
    scene.roadmaps.push_back(viewRoadmapOf(scenario, std::filesystem::path(path).filename().string(), stored.roadmap,
                                           recordedCompression(stored, path),
                                           querier.pathStates({scenario.start, scenario.goal})));
  }
}

ViewScene sceneOf(const Options& o) {
  if (isRobotScenario(o.scenario)) {
    TriangleMesh world;
    const RobotScenario scenario = loadRobotScenario(o.scenario, EndpointCheck::Require, &world);
    checkOutputs({o.output}, scenario.files);
    ViewScene scene = viewSceneOf(scenario, world);
    addRoadmaps(o, scenario, scene);
    return scene;
  }
  const ScenarioFile file = parseScenarioFile(resolveScenarioPath(o.scenario));
  const auto meshes = loadScenarioMeshes(file);
  const Scenario scenario = scenarioOf(file, meshes);
  checkOutputs({o.output}, scenario.files);
  ViewScene scene = viewSceneOf(scenario, meshes.robot, meshes.world);
  addRoadmaps(o, scenario, scene);
  return scene;
}

int view(const Options& o) {
  checkOutputs({o.output}, o.roadmaps);
  const std::string three_js = readThreeJs(o.three_js);
  const ViewScene scene = sceneOf(o);
  writeFileAtomically(o.output, viewPage(scene, three_js));
  std::size_t answered = 0;
  for (const auto& v : scene.roadmaps) answered += v.path.has_value();
  std::printf("view of %s: %zu roadmaps (%zu answer the start/goal query) -> %s (%.1f MB, open it in a browser)\n",
              scene.name.c_str(), scene.roadmaps.size(), answered, o.output.c_str(),
              static_cast<double>(std::filesystem::file_size(o.output)) / 1e6);
  return 0;
}

}  // namespace

void addViewCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "view", "Write one self-contained HTML page (three.js inside, no network needed) with the scenario's meshes, "
              "each roadmap's vertices (a rigid body's positions, a robot arm's wrist positions; hover: the state) "
              "and edges in its own colour with a toggle, their counts and compression, and the robot (every link "
              "of an arm) moving along each roadmap's start/goal path");
  cmd->add_option("roadmaps", o->roadmaps, "Roadmap files (.h5) of the scenario")->required();
  cmd->add_option("--scenario,-s", o->scenario, "Scenario (built-in name or .cfg)")->required();
  cmd->add_option("--output,-o", o->output, "Page to write (.html)")->required();
  cmd->add_option("--three-js", o->three_js, "three.js to embed (three.min.js)")->capture_default_str();
  cmd->callback([&run, o] { run = [o] { return view(*o); }; });
}

}  // namespace rsec::app
