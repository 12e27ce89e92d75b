// rsec generate: a PRM* roadmap of a scenario, in parallel, to HDF5.
#include <cstdio>
#include <memory>

#include "common/commands.h"
#include "common/console.h"
#include "common/json_records.h"
#include "common/roadmap_files.h"
#include "rsec/core/prm_star.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string scenario, output, preset = "normal";
  std::optional<std::size_t> vertices;
  std::optional<unsigned> k;
  std::optional<double> radius;
  std::string connect = "knearest";
  std::uint64_t seed = 1;
  CertificateMode certificates = CertificateMode::Auto;
  bool quiet = false;
};

int generate(const Options& o) {
  checkOutputs({o.output}, {});
  PrmSettings settings = PrmSettings::preset(o.preset, o.vertices, o.k);
  if (o.radius) {
    settings.radius = o.radius;
    settings.k.reset();
  }
  settings.connect = parsePrmConnect(o.connect);
  if (settings.connect == PrmConnect::Ompl) settings.k = o.k;  // not the preset's; one given is refused
  settings.seed = o.seed;
  settings.certificates = o.certificates;
  settings.validate();
  const Scenario scenario = loadScenario(o.scenario);
  const TbbExecutor executor;
  PrmStar prm(scenario, settings, executor);
  ProgressPrinter progress(o.quiet);
  const Roadmap g = prm.build(progress.fn());
  progress.finish();
  saveRoadmap(o.output, g, roadmapInfo(o.scenario, scenario, "prm_star", toJson(settings).dump(), settings.seed));
  const auto& st = prm.stats();
  const auto sum = summarize(g);
  std::printf(
      "generated %s: %zu vertices, %zu edges (of %zu candidates), average degree %.1f, %llu collision checks, "
      "%llu distance queries (certificates %s), %.2f s (nearest neighbours %.2f s), threads %d -> %s\n",
      scenario.name.c_str(), sum.vertices, sum.edges, st.candidate_edges, sum.average_degree,
      static_cast<unsigned long long>(st.collision_checks), static_cast<unsigned long long>(st.distance_queries),
      prm.planner().certificates().enabled ? "on" : "off", st.seconds, st.nearest_seconds, executor.concurrency(),
      o.output.c_str());
  return 0;
}

}  // namespace

void addGenerateCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("generate", "Build a k-nearest PRM* roadmap in parallel and store it as HDF5");
  cmd->add_option("--scenario,-s", o->scenario, "Built-in name (easy, cubicles, bugtrap, alpha) or path to a .cfg")
      ->required();
  cmd->add_option("--output,-o", o->output, "Output roadmap file (.h5)")->required();
  cmd->add_option("--preset", o->preset,
                  "normal: 5,000 vertices, PRM* k; dense: 20,000 vertices, k = 110 (~1.2M edges on cubicles); "
                  "quick: 1,000 vertices")
      ->capture_default_str()
      ->check(CLI::IsMember(PrmSettings::presetNames()));
  cmd->add_option("--vertices,-n", o->vertices, "Number of vertices (overrides the preset)")
      ->check(wholeNumber());
  cmd->add_option("--k", o->k, "Nearest neighbours per vertex (default: ceil(e(1+1/6) ln n) as OMPL's PRMstar)")
      ->check(wholeNumber());
  cmd->add_option("--radius", o->radius, "Connect all pairs within this SE(3) distance instead of k-nearest")
      ->excludes("--k");
  cmd->add_option("--connect", o->connect,
                  "knearest: each vertex with its k nearest (edges from both ends: average degree above k); ompl: "
                  "OMPL PRMstar's edge set, vertex i with its ceil(e(1+1/6) ln(i+1)) nearest earlier vertices "
                  "(sparser; no --k or --radius)")
      ->capture_default_str()
      ->check(CLI::IsMember(prmConnectNames()));
  cmd->add_option("--seed", o->seed, "Random seed: the same seed gives the same roadmap with any thread count")
      ->check(wholeNumber())
      ->capture_default_str();
  addCertificatesOption(*cmd, o->certificates);
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  cmd->callback([&run, o] { run = [o] { return generate(*o); }; });
}

}  // namespace rsec::app
