// rsec generate: a PRM* roadmap of a scenario, in parallel, to HDF5.
#include <cstdio>
#include <memory>

#include "common/commands.h"
#include "common/console.h"
#include "common/json_records.h"
#include "common/generation.h"
#include "common/roadmap_files.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string scenario, output, setting = "normal";
  std::optional<std::size_t> vertices;
  std::optional<unsigned> k;
  std::optional<double> radius;
  std::string connect = "knearest", generator = "rsec";
  std::uint64_t seed = 1;
  CertificateMode certificates = CertificateMode::Auto;
  OmplPhases phases;
  bool quiet = false;
};

PrmSettings settingsOf(const Options& o, Generator generator) {
  PrmSettings settings = PrmSettings::preset(o.setting, o.vertices, o.k);
  if (o.radius) {
    settings.radius = o.radius;
    settings.k.reset();
  }
  settings.connect = parsePrmConnect(o.connect);
  if (settings.connect == PrmConnect::Ompl) settings.k = o.k;  // not the preset's; one given is refused
  if (generator == Generator::OmplPrmStar && (o.k || o.radius || settings.connect != PrmConnect::KNearest))
    throw SettingsError("generator: ompl connects as OMPL's PRMstar does: no --k, --radius or --connect");
  settings.seed = o.seed;
  settings.certificates = o.certificates;
  settings.validate();
  return settings;
}

// Stores the roadmap and prints the summary line: the same for a rigid body and a robot.
template <class Sc, class G>
int store(const Options& o, const Sc& scenario, const BasicGenerated<G>& out, std::uint64_t seed, int threads) {
  saveRoadmap(o.output, out.roadmap, roadmapInfo(o.scenario, scenario, out.generator, out.parameters.dump(), seed));
  const auto sum = summarize(out.roadmap);
  std::printf("generated %s: %zu vertices, %zu edges (%s), average degree %.1f, %llu collision checks, %.2f s, "
              "threads %d -> %s\n",
              scenario.name.c_str(), sum.vertices, sum.edges, out.summary.c_str(), sum.average_degree,
              static_cast<unsigned long long>(out.collision_checks), out.seconds, threads, o.output.c_str());
  return 0;
}

template <class Sc>
int generateIn(const Options& o, const Sc& scenario, Generator generator, const PrmSettings& settings) {
  checkOutputs({o.output}, scenario.files);
  const TbbExecutor executor;
  ProgressPrinter progress(o.quiet);
  const auto out = generateRoadmap(generator, scenario, settings, executor, progress.fn(), o.phases);
  progress.finish();
  return store(o, scenario, out, settings.seed, generator == Generator::Rsec ? executor.concurrency() : 1);
}

int generate(const Options& o) {
  checkOutputs({o.output}, {});
  const Generator generator = parseGenerator(o.generator);
  const PrmSettings settings = settingsOf(o, generator);
  if (isRobotScenario(o.scenario)) return generateIn(o, loadRobotScenario(o.scenario), generator, settings);
  return generateIn(o, loadScenario(o.scenario), generator, settings);
}

}  // namespace

void addGenerateCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("generate", "Build a PRM* roadmap (rsec's, in parallel, or OMPL's own PRMstar) and store it as HDF5");
  cmd->add_option("--scenario,-s", o->scenario,
                  "Built-in name (easy, cubicles, bugtrap, alpha; panda_shelf, a robot arm in its joint space) or "
                  "path to a .cfg")
      ->required();
  cmd->add_option("--output,-o", o->output, "Output roadmap file (.h5)")->required();
  cmd->add_option("--setting", o->setting,
                  "normal: 5,000 vertices, PRM* k; dense: 20,000 vertices, k = 110 (~1.2M edges on cubicles); "
                  "quick: 1,000 vertices")
      ->capture_default_str()
      ->check(CLI::IsMember(PrmSettings::presetNames()));
  cmd->add_option("--vertices,-n", o->vertices, "Number of vertices (overrides the preset)")
      ->check(wholeNumber());
  cmd->add_option("--k", o->k,
                  "Nearest neighbours per vertex (default: ceil(e(1+1/d) ln n) as OMPL's PRMstar, d the space's "
                  "dimension: 6 for a rigid body, the joint count for a robot)")
      ->check(wholeNumber());
  cmd->add_option("--radius", o->radius,
                  "Connect all pairs within this distance (SE(3)'s, or the joint space's) instead of k-nearest")
      ->excludes("--k");
  cmd->add_option("--connect", o->connect,
                  "knearest: each vertex with its k nearest (edges from both ends: average degree above k); ompl: "
                  "the edges of OMPL PRMstar's growth phase, vertex i with its ceil(e(1+1/6) ln(i+1)) nearest "
                  "earlier vertices (no --k or --radius; OMPL's own roadmaps also expand: --generator ompl)")
      ->capture_default_str()
      ->check(CLI::IsMember(prmConnectNames()));
  cmd->add_option("--generator", o->generator,
                  "rsec: rsec's parallel PRM* (--connect decides how vertices are joined); ompl: OMPL's own "
                  "og::PRMstar on the scenario (SE3StateSpace, or a robot's RealVectorStateSpace), growing and expanding the roadmap in turn as its solve() does (by "
                  "collision checks instead of time, so that a seed fixes the roadmap), one thread, with about half "
                  "the edges of its growth alone (docs/OMPL.md)")
      ->capture_default_str()
      ->check(CLI::IsMember(generatorNames()));
  cmd->add_option("--seed", o->seed, "Random seed: the same seed gives the same roadmap with any thread count")
      ->check(wholeNumber())
      ->capture_default_str();
  addOmplPhaseOptions(*cmd, o->phases);
  addCertificatesOption(*cmd, o->certificates);
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  refuseRenamed(*cmd, "--preset", "now --setting, as in rsec batch");
  refuseRenamed(*cmd, "--planner", "now --generator (rsec or ompl), as in rsec batch");
  cmd->callback([&run, o] { run = [o] { return generate(*o); }; });
}

}  // namespace rsec::app
