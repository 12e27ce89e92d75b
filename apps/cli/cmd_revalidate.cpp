// rsec revalidate ROADMAP -s SCENE -o OUT: a stored roadmap checked in
// another scene of the same robot, kept as that scene allows it, with what
// the scene took recorded in the file it writes.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "common/commands.h"
#include "common/console.h"
#include "common/json_records.h"
#include "common/roadmap_files.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/core/revalidation/revalidation.h"
#include "rsec/io/atomic_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string roadmap, scene, output;
  std::optional<std::string> json;
  bool repair = false, quiet = false;
  CertificateMode certificates = CertificateMode::Auto;
};

std::vector<std::string> outputsOf(const Options& o) {
  std::vector<std::string> out{o.output};
  if (o.json) out.push_back(*o.json);
  return out;
}

template <class Sc, class G>
int revalidateIn(const Options& o, const Sc& scene, const BasicStoredRoadmap<G>& stored) {
  checkOutputs(outputsOf(o), scene.files);
  const TbbExecutor executor;
  const Stopwatch clock;
  ProgressPrinter progress(o.quiet);
  const auto r = revalidate(scene, stored.roadmap, executor,
                            {.repair = o.repair, .certificates = calibrateCertificates(scene, o.certificates)},
                            progress.fn());
  progress.finish();
  const double seconds = clock.seconds();
  const auto& f = r.figures;
  const RoadmapInfo info = revalidatedInfo(std::filesystem::absolute(o.roadmap).string(), stored, o.scene, scene,
                                           o.repair, seconds, toJson(f));
  saveRoadmap(o.output, r.roadmap, info);
  if (o.json) writeFileAtomically(*o.json, nlohmann::json::parse(info.parameters).dump(1) + "\n");
  std::printf("revalidated %s in %s in %.2f s: kept %zu of %zu vertices and %zu of %zu edges (lost %zu vertices, %zu "
              "blocked edges, %zu originals%s); components %zu -> %zu, the largest %.1f%% -> %.1f%% of the vertices; "
              "%llu collision checks, %llu distance queries -> %s\n",
              o.roadmap.c_str(), scene.name.c_str(), seconds, f.vertices - f.lost_vertices, f.vertices,
              f.edges - f.lost_edges, f.edges, f.lost_vertices, f.blocked_edges, f.lost_originals,
              o.repair ? (", restored " + std::to_string(f.restored_vertices) + " originals with " +
                          std::to_string(f.restored_edges) + " edges")
                             .c_str()
                       : "",
              f.components_before, f.components_after, 100 * f.largest_component_before,
              100 * f.largest_component_after, static_cast<unsigned long long>(f.checks.collision),
              static_cast<unsigned long long>(f.checks.distance), o.output.c_str());
  return 0;
}

int revalidateCommand(const Options& o) {
  checkOutputs(outputsOf(o), {o.roadmap});
  return withRoadmapInScene(o.roadmap, o.scene, std::nullopt,
                            [&](const auto& scene, const auto& stored) { return revalidateIn(o, scene, stored); });
}

}  // namespace

void addRevalidateCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "revalidate",
      "Check every vertex and edge of a stored roadmap in another scene of the same robot (in parallel, with "
      "certificates where they pay) and keep what the scene allows: vertices out of its bounds or in collision go "
      "with their edges, blocked edges go. The output records the scene it was validated in and what was lost "
      "(vertices, edges, originals, components); an unchanged scene gives the roadmap itself. Queries on it join as "
      "many vertices as on the input, so `rsec plan` on it answers as `rsec plan --lazy` on the input in this scene");
  cmd->add_option("roadmap", o->roadmap, "The roadmap (.h5), of any scene of the robot")->required();
  cmd->add_option("--scenario,-s", o->scene, "The scene to validate it in: a built-in or a .cfg of the same robot")
      ->required();
  cmd->add_option("--output,-o", o->output, "The revalidated roadmap (.h5)")->required();
  cmd->add_option("--json", o->json, "Also write what was lost and restored here (JSON)");
  cmd->add_flag("--repair", o->repair,
                "Bring back, from the provenance, each original vertex of a lost vertex that the scene allows, joined "
                "where the motion is valid to the lost vertex's kept neighbours and to the originals restored around "
                "it (each is within the drift bound of where the lost vertex stood)");
  addCertificatesOption(*cmd, o->certificates);
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  cmd->callback([&run, o] { run = [o] { return revalidateCommand(*o); }; });
}

}  // namespace rsec::app
