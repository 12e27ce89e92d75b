// rsec sparsify IN -o OUT: RSEC (or a spanner baseline) on a stored roadmap.
#include <chrono>
#include <cstdio>
#include <memory>

#include "commands.h"
#include "console.h"
#include "json_records.h"
#include "roadmap_files.h"
#include "rsec/core/rsec.h"
#include "rsec/core/spanner.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string input, output, method = "rsec";
  std::optional<std::string> scenario;
  RsecSettings rsec;
  SpannerSettings spanner;
  std::string point = "random", heuristic = "deg_sum", reinsert = "on";
  bool quiet = false;
};

// Writes the result with its provenance: the method's parameters and where the input came from.
void saveSparse(const Options& o, const RoadmapInfo& input, const RoadmapSummary& before, const Scenario& scenario,
                const Roadmap& sparse, const std::string& generator, nlohmann::json params, std::uint64_t seed) {
  params["input"] = o.input;
  params["input_generator"] = input.generator;
  params["input_vertices"] = before.vertices;  // for `rsec roadmap info`'s compression
  params["input_edges"] = before.edges;
  saveRoadmap(o.output, sparse, roadmapInfo(input.scenario, scenario, generator, params.dump(), seed));
}

// The baselines: edges removed, vertices kept; no collision checks.
int spanner(const Options& o, StoredRoadmap stored, const Scenario& scenario) {
  o.spanner.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const bool greedy = o.method == "greedy_spanner";
  if (const unsigned k = effectiveSpannerK(o.spanner.k, stored.roadmap.vertexCount()); !greedy && k < o.spanner.k)
    std::fprintf(stderr, "rsec sparsify: note: --k %u is clamped to %u (= ceil(|V|/2)): from there on the stretch "
                 "bound 2k-1 promises no more than a minimum spanning forest does\n", o.spanner.k, k);
  const Roadmap sparse = greedy ? greedySpanner(stored.roadmap, o.spanner.stretch)
                                : baswanaSenSpanner(stored.roadmap, o.spanner.k, o.spanner.seed);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  saveSparse(o, stored.info, summarize(stored.roadmap), scenario, sparse, o.method, spannerParameters(o.method, o.spanner), o.spanner.seed);
  std::printf("sparsified %s with %s: |E| %zu -> %zu, |V| %zu, compression %.2f, %.2f s -> %s\n", o.input.c_str(),
              o.method.c_str(), stored.roadmap.edgeCount(), sparse.edgeCount(), sparse.vertexCount(),
              roadmapSize(stored.roadmap) / roadmapSize(sparse), seconds, o.output.c_str());
  return 0;
}

int rsecMethod(Options o, StoredRoadmap stored, const Scenario& scenario) {
  o.rsec.point = parseContractionPoint(o.point);
  o.rsec.heuristic = parseEdgeOrder(o.heuristic);
  o.rsec.reinsert = o.reinsert == "on";
  o.rsec.validate();
  const auto before = summarize(stored.roadmap);
  const double size_before = roadmapSize(stored.roadmap);
  const TbbExecutor executor;
  Rsec rsec(scenario, o.rsec, executor);
  ProgressPrinter progress(o.quiet);
  const Roadmap sparse = rsec.run(std::move(stored.roadmap), progress.fn());
  progress.finish();
  saveSparse(o, stored.info, before, scenario, sparse, "rsec", toJson(o.rsec), o.rsec.seed);
  const auto after = summarize(sparse);
  const auto& st = rsec.stats();
  const auto n = [](std::uint64_t x) { return static_cast<unsigned long long>(x); };
  std::printf(
      "sparsified %s with rsec (drift %g, %s, %s): |V| %zu -> %zu, |E| %zu -> %zu, compression %.2f, "
      "%llu attempts, %llu contractions, %llu reinsertions, %llu local-planner calls (%llu skipped), "
      "%llu collision checks, %llu distance queries, %.2f s, threads %d%s -> %s\n",
      o.input.c_str(), o.rsec.drift, o.heuristic.c_str(), o.point.c_str(), before.vertices, after.vertices,
      before.edges, after.edges, size_before / roadmapSize(sparse), n(st.attempts), n(st.contractions),
      n(st.reinsertions), n(st.local_planner_calls), n(st.checks.motions_skipped), n(st.collision_checks),
      n(st.distance_queries), st.seconds, executor.concurrency(), st.stopped_early ? ", stopped early" : "",
      o.output.c_str());
  std::printf("  attempts failed: %llu drift (%llu ancestor scans), %llu point in collision, %llu motion; "
              "%llu point clearances; %llu speculative evaluations thrown away (%llu motions)\n",
              n(st.checks.drift_failures), n(st.checks.drift_scans), n(st.checks.point_failures),
              n(st.checks.motion_failures), n(st.checks.point_clearances), n(st.wasted_evaluations),
              n(st.wasted_motion_checks));
  return 0;
}

int sparsify(Options o) {
  checkOutputs({o.output}, {o.input});
  o.spanner.seed = o.rsec.seed;
  StoredRoadmap stored = loadRoadmap(o.input);
  const Scenario scenario = scenarioOf(stored, o.input, o.scenario);
  return o.method == "rsec" ? rsecMethod(o, std::move(stored), scenario) : spanner(o, std::move(stored), scenario);
}

}  // namespace

void addSparsifyCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("sparsify", "Sparsify a stored roadmap with RSEC or a spanner baseline");
  cmd->add_option("input", o->input, "Input roadmap (.h5)")->required();
  cmd->add_option("--output,-o", o->output, "Output roadmap (.h5), keeping provenance")->required();
  cmd->add_option("--scenario,-s", o->scenario, "Scenario (default: the one the input names)");
  cmd->add_option("--method,-m", o->method,
                  "rsec (edge contraction), spanner (Baswana-Sen (2k-1)-spanner) or greedy_spanner (greedy t-spanner); the output's generator attribute")
      ->capture_default_str()
      ->check(CLI::IsMember(std::vector<std::string>(kGenerators.begin() + 1, kGenerators.end())));  // all but prm_star
  cmd->add_option("--k", o->spanner.k, "spanner: stretch parameter k >= 1 (stretch 2k-1; k = 1 keeps every edge)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--stretch", o->spanner.stretch, "greedy_spanner: stretch t >= 1")->capture_default_str();
  cmd->add_option("--drift,-d", o->rsec.drift,
                  "Drift bound as a share of the workspace bounding-box diagonal (the paper's tables: 0.01 ... "
                  "0.16, see results/README.md)")
      ->capture_default_str();
  cmd->add_option("--heuristic", o->heuristic,
                  "Edge order: deg_sum (low degree sum first), fifo, compressibility (|N∩N|/|N∪N|, high first), "
                  "clearance (high first)")
      ->capture_default_str()
      ->check(CLI::IsMember(edgeOrderNames()));
  cmd->add_option("--point", o->point,
                  "Contraction point: random (along the edge), midpoint, endpoint (the busier end: fewer checks)")
      ->capture_default_str()
      ->check(CLI::IsMember(contractionPointNames()));
  cmd->add_option("--reinsert", o->reinsert,
                  "Retry a failed edge after a contraction changes its endpoints' neighbours")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--seed", o->rsec.seed, "Seed of the random contraction points (rsec) or cluster sampling (spanner)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--window", o->rsec.window,
                  "rsec: attempts evaluated ahead of the commit (default: 8 per thread, 1 with one thread); any size "
                  "gives the same roadmap")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--target-compression", o->rsec.target_compression, "Stop once this compression factor is reached");
  cmd->add_option("--max-seconds", o->rsec.max_seconds, "Stop after this many seconds");
  addCertificatesOption(*cmd, o->rsec.certificates);
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  cmd->callback([&run, o] { run = [o] { return sparsify(*o); }; });
}

}  // namespace rsec::app
