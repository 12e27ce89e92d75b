// rsec roadmap check FILE: re-validate a stored roadmap independently.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_records.h"
#include "roadmap_files.h"
#include "rsec/core/roadmap_check.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string file;
  std::optional<std::string> scenario;
  bool structure_only = false;
};

// The drift bound a sparsified roadmap promises, from its recorded parameters.
std::optional<double> recordedDrift(const StoredRoadmap& stored, const Scenario& s) {
  const auto params = nlohmann::json::parse(stored.info.parameters, nullptr, false);
  if (stored.info.generator != "rsec" || !params.is_object() || !params.contains("drift")) return std::nullopt;
  return params["drift"].get<double>() * s.workspaceDiagonal();
}

int check(const Options& o) {
  const StoredRoadmap stored = loadRoadmap(o.file);
  const Scenario scenario = scenarioOf(stored, o.file, o.scenario);
  const TbbExecutor executor;
  const auto problems = checkRoadmap(scenario, stored.roadmap, executor,
                                     {!o.structure_only, recordedDrift(stored, scenario)});
  for (const auto& p : problems) std::printf("%s: %s\n", o.file.c_str(), p.c_str());
  const auto sum = summarize(stored.roadmap);
  std::printf("%s %s: %zu vertices, %zu edges, %zu components, generator %s, %zu problems\n",
              problems.empty() ? "ok" : "FAILED", o.file.c_str(), sum.vertices, sum.edges,
              componentCount(stored.roadmap), stored.info.generator.c_str(), problems.size());
  return problems.empty() ? 0 : 1;
}

}  // namespace

void addRoadmapCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("roadmap", "Inspect stored roadmaps");
  cmd->require_subcommand(1);
  auto* check_cmd = cmd->add_subcommand(
      "check", "Re-validate a roadmap: structure, weights, provenance, vertex validity, every edge under the local "
               "planner, and the drift bound of an RSEC result. Exit 1 when a problem is found");
  check_cmd->add_option("file", o->file, "Roadmap file (.h5)")->required();
  check_cmd->add_option("--scenario,-s", o->scenario, "Scenario to check against (default: the one the file names)");
  check_cmd->add_flag("--structure-only", o->structure_only, "Skip the collision checks");
  check_cmd->callback([&run, o] { run = [o] { return check(*o); }; });
}

}  // namespace rsec::app
