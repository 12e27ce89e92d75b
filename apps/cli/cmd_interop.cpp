// rsec import / rsec export: roadmaps from and to OMPL's files
// (PlannerDataStorage archives, GraphML).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "common/commands.h"
#include "common/roadmap_files.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/ompl_files.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct ImportOptions {
  std::optional<std::string> ompl, graphml;
  std::string scenario, output;
  bool drop_invalid = false;
};

template <class Sc>
int importIn(const ImportOptions& o, const std::string& source, const Sc& scenario) {
  checkOutputs({o.output}, scenario.files);
  const auto in = o.ompl ? importPlannerData(source, scenario) : importGraphML(source, scenario);
  const RoadmapDefects defects = findDefects(scenario, in.roadmap, TbbExecutor());
  const auto g = screened(source, in.roadmap, defects, o.drop_invalid, "--drop-invalid");
  const nlohmann::json params = {{"source", std::filesystem::absolute(source).string()},
                                 {"source_format", !o.ompl               ? "ompl-graphml"
                                                   : in.moveit_layout ? "moveit-planner-data-storage"
                                                                      : "ompl-planner-data-storage"},
                                 {"archive_vertices", in.archive_vertices},
                                 {"archive_edges", in.archive_edges},
                                 {"weights", "recomputed with rsec's metric"},
                                 {"weights_changed", in.weights_changed},
                                 {"dropped_vertices", in.roadmap.vertexCount() - g.vertexCount()},
                                 {"dropped_edges", in.roadmap.edgeCount() - g.edgeCount()}};
  saveRoadmap(o.output, g, roadmapInfo(o.scenario, scenario, "ompl_import", params.dump(), 0));
  const auto sum = summarize(g);
  std::printf("imported %s: %zu vertices, %zu edges (%zu directed edges in the file), average degree %.1f; "
              "weights recomputed with rsec's metric (%zu differed from the stored ones); every vertex and motion "
              "valid%s -> %s\n",
              source.c_str(), sum.vertices, sum.edges, in.archive_edges, sum.average_degree, in.weights_changed,
              defects.empty() ? ""
                              : (" after dropping " + std::to_string(defects.out_of_bounds.size()) + " vertices out of bounds, " +
                                 std::to_string(defects.in_collision.size()) + " in collision and " +
                                 std::to_string(defects.blocked_edges.size()) + " blocked edges")
                                    .c_str(),
              o.output.c_str());
  return 0;
}

int importRoadmap(const ImportOptions& o) {
  if (o.ompl.has_value() == o.graphml.has_value()) throw SettingsError("import: give either --ompl FILE or --graphml FILE");
  const std::string source = o.ompl ? *o.ompl : *o.graphml;
  checkOutputs({o.output}, {source});
  if (isRobotScenario(o.scenario)) return importIn(o, source, loadRobotScenario(o.scenario));
  return importIn(o, source, loadScenario(o.scenario));
}

struct ExportOptions {
  std::string input;
  std::optional<std::string> scenario, ompl, graphml;
  bool largest_component = false, moveit = false;
};

template <class Sc>
int exportIn(const ExportOptions& o, const Sc& scenario, const BasicStoredRoadmap<typename Sc::Roadmap>& stored) {
  const std::size_t components = componentCount(stored.roadmap);
  const auto g = o.largest_component ? largestComponent(stored.roadmap) : stored.roadmap;
  if (o.ompl) exportPlannerData(*o.ompl, g, scenario, o.moveit);
  if (o.graphml) exportGraphML(*o.graphml, g, scenario);
  std::printf("exported %s: %zu vertices, %zu edges (each as both directions, as OMPL's PRM stores them)%s -> %s\n",
              o.input.c_str(), g.vertexCount(), g.edgeCount(),
              o.largest_component ? ", its largest component" : "",
              (o.ompl.value_or("") + (o.ompl && o.graphml ? ", " : "") + o.graphml.value_or("")).c_str());
  if (o.ompl && components > 1 && !o.largest_component)
    std::fprintf(stderr, "rsec export: warning: %zu connected components; OMPL 1.5's PRM merges a loaded roadmap's "
                 "components (ompl#1112) and may then fail a query; --largest-component exports one\n", components);
  return 0;
}

int exportRoadmap(const ExportOptions& o) {
  if (!o.ompl && !o.graphml) throw SettingsError("export: give --ompl OUT, --graphml OUT or both");
  std::vector<std::string> outputs;
  for (const auto& out : {o.ompl, o.graphml})
    if (out) outputs.push_back(*out);
  checkOutputs(outputs, {o.input});
  return withStoredRoadmap(o.input, o.scenario, [&](const auto& scenario, const auto& stored) {
    checkOutputs(outputs, scenario.files);
    return exportIn(o, scenario, stored);
  });
}

}  // namespace

void addInteropCommands(CLI::App& app, Run& run) {
  auto in = std::make_shared<ImportOptions>();
  auto* imp = app.add_subcommand(
      "import", "Read a roadmap that OMPL saved (PlannerDataStorage: OMPL's PRM family, MoveIt; or printGraphML) for "
                "an SE(3) problem, or a robot's in its joint space (a RealVectorStateSpace), into rsec's HDF5 format. The file is read by a strict parser (every count and length "
                "checked against the file before use); weights are recomputed with rsec's metric; every vertex and "
                "motion is re-validated in the scenario");
  auto* ompl = imp->add_option("--ompl", in->ompl, "PlannerDataStorage archive written by OMPL 1.5");
  imp->add_option("--graphml", in->graphml, "GraphML written by OMPL's PlannerData::printGraphML (states to 6 digits)")
      ->excludes(ompl);
  imp->add_option("--scenario,-s", in->scenario, "Scenario the roadmap was built for (built-in name or .cfg)")
      ->required();
  imp->add_option("--output,-o", in->output, "Output roadmap file (.h5)")->required();
  imp->add_flag("--drop-invalid", in->drop_invalid,
                "Leave out vertices outside the scenario's bounds or in collision (with their edges) and edges whose "
                "motion is in collision. Without it such a file is refused (exit 2), so that what is written always "
                "passes `rsec roadmap check`");
  imp->callback([&run, in] { run = [in] { return importRoadmap(*in); }; });

  auto ex = std::make_shared<ExportOptions>();
  auto* exp = app.add_subcommand(
      "export", "Write a roadmap for OMPL: a PlannerDataStorage archive that PlannerDataStorage::load reads and that "
                "seeds og::PRM(si, data), and/or GraphML (PlannerData::printGraphML). OMPL 1.5's PRM merges a "
                "loaded roadmap's components into one (ompl#1112, fixed in 1.7): export connected roadmaps");
  exp->add_option("input", ex->input, "Roadmap file (.h5)")->required();
  auto* ompl_opt = exp->add_option("--ompl", ex->ompl, "PlannerDataStorage archive to write");
  exp->add_option("--graphml", ex->graphml, "GraphML file to write");
  exp->add_option("--scenario,-s", ex->scenario, "Scenario (default: the one the file names)");
  exp->add_flag("--moveit", ex->moveit,
                "A robot's archive in MoveIt's layout (its ModelBasedStateSpace: a tag, then the group's variables), "
                "as MoveIt's store_planner_data writes and load_planner_data reads it; rsec import reads either")
      ->needs(ompl_opt);
  exp->add_flag("--largest-component", ex->largest_component,
                "Export only the largest connected component (for OMPL 1.5's PRM, see above)");
  exp->callback([&run, ex] { run = [ex] { return exportRoadmap(*ex); }; });
}

}  // namespace rsec::app
