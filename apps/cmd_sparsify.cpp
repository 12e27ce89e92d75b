// rsec sparsify IN -o OUT: RSEC, a hybrid or a baseline on a stored roadmap (sparsifiers.h).
#include <cstdio>
#include <memory>

#include "commands.h"
#include "console.h"
#include "json_records.h"
#include "roadmap_files.h"
#include "sparsifiers.h"
#include "rsec/io/atomic_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string input, output, method = "rsec";
  std::optional<std::string> scenario, profile;
  MethodSettings m;
  std::optional<double> max_seconds;  // rsec's or spars2's time limit
  std::optional<std::size_t> relax;   // relaxed's unjoined neighbours (default 2)
  double stretch = 3.0;               // greedy_spanner's or spars2's
  std::string point = "random", heuristic = "deg_sum", reinsert = "paper";
  bool quiet = false;
};

// Writes the result with its provenance: the method's parameters and where the input came from.
void saveSparse(const Options& o, const RoadmapInfo& input, const RoadmapSummary& size, const Scenario& scenario,
                const Sparsified& s) {
  nlohmann::json params = s.parameters;
  params["input"] = o.input;
  params["input_generator"] = input.generator;
  params["input_vertices"] = size.vertices;  // for `rsec roadmap info`'s compression
  params["input_edges"] = size.edges;
  const std::uint64_t seed = o.m.method == Method::Spars2 ? o.m.spars2.seed : o.m.rsec.seed;
  saveRoadmap(o.output, s.roadmap, roadmapInfo(input.scenario, scenario, toString(o.m.method), params.dump(), seed));
}

void printRsecStats(const RsecStats& st) {
  const auto n = [](std::uint64_t x) { return static_cast<unsigned long long>(x); };
  std::printf("  %llu attempts, %llu contractions, %llu reinsertions, %llu local-planner calls (%llu skipped), "
              "%llu collision checks, %llu distance queries%s\n",
              n(st.attempts), n(st.contractions), n(st.reinsertions), n(st.local_planner_calls),
              n(st.checks.motions_skipped), n(st.collision_checks), n(st.distance_queries),
              st.stopped_early ? ", stopped early" : "");
  std::printf("  attempts failed: %llu drift (%llu ancestor scans), %llu point in collision, %llu motion; "
              "%llu point clearances; %llu speculative evaluations thrown away (%llu motions)\n",
              n(st.checks.drift_failures), n(st.checks.drift_scans), n(st.checks.point_failures),
              n(st.checks.motion_failures), n(st.checks.point_clearances), n(st.wasted_evaluations),
              n(st.wasted_motion_checks));
  if (st.relaxed_contractions || st.relax_refusals)
    std::printf("  relaxed: %llu contractions left %llu neighbours unjoined; %llu refused (a detour too long)\n",
                n(st.relaxed_contractions), n(st.unjoined_neighbors), n(st.relax_refusals));
  if (st.stretch_refusals) std::printf("  stretch guard: %llu contractions refused\n", n(st.stretch_refusals));
}

// What the method is, in the summary line.
std::string described(const Options& o) {
  char text[160];
  switch (o.m.method) {
    case Method::Rsec: std::snprintf(text, sizeof text, "rsec (drift %g, %s, %s)", o.m.rsec.drift, o.heuristic.c_str(), o.point.c_str()); break;
    case Method::Spanner: std::snprintf(text, sizeof text, "spanner (k %u)", o.m.spanner.k); break;
    case Method::GreedySpanner: std::snprintf(text, sizeof text, "greedy_spanner (stretch %g)", o.m.spanner.stretch); break;
    case Method::Hybrid: std::snprintf(text, sizeof text, "hybrid (spanner k %u, then rsec drift %g, %s)", o.m.spanner.k, o.m.rsec.drift, o.heuristic.c_str()); break;
    case Method::Relaxed:
      std::snprintf(text, sizeof text, "relaxed (drift %g, %s, %s, up to %zu unjoined within stretch %g)", o.m.rsec.drift,
                    o.heuristic.c_str(), o.point.c_str(), o.m.rsec.relax, o.m.rsec.relax_stretch);
      break;
    case Method::Spars2:
      std::snprintf(text, sizeof text, "spars2 (stretch %g, sparse delta %g, dense delta %g, %u failures)",
                    o.m.spars2.stretch, o.m.spars2.sparse_delta, o.m.spars2.dense_delta, o.m.spars2.max_failures);
      break;
  }
  std::string out = text;
  if (o.m.rsec.max_stretch && contracts(o.m.method)) {
    std::snprintf(text, sizeof text, ", stretch guard %g", *o.m.rsec.max_stretch);
    out += text;
  }
  return out;
}

int sparsify(Options o) {
  checkOutputs(o.profile ? std::vector{o.output, *o.profile} : std::vector{o.output}, {o.input});
  o.m.method = parseMethod(o.method);
  o.m.rsec.point = parseContractionPoint(o.point);
  o.m.rsec.heuristic = parseEdgeOrder(o.heuristic);
  o.m.rsec.reinsert = parseReinsertion(o.reinsert);
  o.m.rsec.max_seconds = o.m.spars2.max_seconds = o.max_seconds;
  o.m.spanner.stretch = o.m.spars2.stretch = o.stretch;
  o.m.spanner.seed = o.m.rsec.seed;
  o.m.spars2.seed = o.m.rsec.seed;
  o.m.rsec.relax = o.relax.value_or(o.m.method == Method::Relaxed ? 2 : 0);
  o.m.validate();  // before the input is read
  StoredRoadmap stored = loadRoadmap(o.input);
  const Scenario scenario = scenarioOf(stored, o.input, o.scenario);
  if (const bool clustered = o.m.method == Method::Spanner || o.m.method == Method::Hybrid;
      clustered && effectiveSpannerK(o.m.spanner.k, stored.roadmap.vertexCount()) < o.m.spanner.k)
    std::fprintf(stderr, "rsec sparsify: note: --k %u is clamped to %u (= ceil(|V|/2)): from there on the stretch "
                 "bound 2k-1 promises no more than a minimum spanning forest does\n", o.m.spanner.k,
                 effectiveSpannerK(o.m.spanner.k, stored.roadmap.vertexCount()));
  const TbbExecutor executor;
  ProgressPrinter progress(o.quiet);
  const auto before = summarize(stored.roadmap);
  const double size_before = roadmapSize(stored.roadmap);
  AttemptProfile profile;
  const Sparsified s = sparsifyWith(o.m, scenario, std::move(stored.roadmap), executor, progress.fn(),
                                    o.profile ? [&](const Roadmap& g, const AttemptRecord& a) { profile.record(g, a); }
                                              : AttemptObserver());
  progress.finish();
  saveSparse(o, stored.info, before, scenario, s);
  if (o.profile) writeFileAtomically(*o.profile, toJson(profile, s.roadmap).dump(2) + "\n");
  const auto after = summarize(s.roadmap);
  std::printf("sparsified %s with %s: |V| %zu -> %zu, |E| %zu -> %zu, compression %.2f, %.2f s, threads %d -> %s\n",
              o.input.c_str(), described(o).c_str(), before.vertices, after.vertices, before.edges, after.edges,
              size_before / roadmapSize(s.roadmap), s.seconds, executor.concurrency(), o.output.c_str());
  if (o.m.method == Method::Hybrid) std::printf("  spanner stage: |E| %zu -> %zu\n", before.edges, s.spanner_edges);
  if (s.rsec) printRsecStats(*s.rsec);
  if (s.spars2)
    std::printf("  %llu samples, %llu collision checks%s\n", static_cast<unsigned long long>(s.spars2->iterations),
                static_cast<unsigned long long>(s.spars2->collision_checks),
                s.spars2->stopped_by_time ? ", stopped by --max-seconds (the roadmap depends on timing)" : "");
  return 0;
}

}  // namespace

void addSparsifyCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("sparsify", "Sparsify a stored roadmap with RSEC or a spanner baseline");
  cmd->add_option("input", o->input, "Input roadmap (.h5)")->required();
  cmd->add_option("--output,-o", o->output, "Output roadmap (.h5), keeping provenance")->required();
  cmd->add_option("--scenario,-s", o->scenario, "Scenario (default: the one the input names)");
  cmd->add_option("--method,-m", o->method,
                  "rsec (edge contraction), spanner (Baswana-Sen (2k-1)-spanner), greedy_spanner (greedy t-spanner), "
                  "hybrid (spanner with --k, then rsec), relaxed (rsec leaving up to --relax neighbours unjoined), spars2 (OMPL's SPARStwo on the scenario; reads only the "
                  "input's scenario and size); the output's generator attribute")
      ->capture_default_str()
      ->check(CLI::IsMember(methodNames()));
  cmd->add_option("--k", o->m.spanner.k, "spanner, hybrid: stretch parameter k >= 1 (stretch 2k-1; k = 1 keeps every edge)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--stretch", o->stretch, "greedy_spanner: stretch t >= 1; spars2: stretch factor t > 1")
      ->capture_default_str();
  cmd->add_option("--sparse-delta", o->m.spars2.sparse_delta,
                  "spars2: visibility range, a share of the space's maximum extent (OMPL's default)")
      ->capture_default_str();
  cmd->add_option("--dense-delta", o->m.spars2.dense_delta,
                  "spars2: interface range, a share of the maximum extent (OMPL's default)")
      ->capture_default_str();
  cmd->add_option("--max-failures", o->m.spars2.max_failures,
                  "spars2: stop after this many samples in a row add nothing (the deterministic stop)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--drift,-d", o->m.rsec.drift,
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
                  "When a failed edge is tried again. paper: whenever a contraction changes an end's neighbours (the "
                  "paper's rule); changed: when the neighbour whose motion refused it is contracted away, and besides "
                  "for --redraws retries with a new random point; off: never")
      ->capture_default_str()
      ->check(CLI::IsMember(reinsertionNames()));
  cmd->add_option("--redraws", o->m.rsec.redraws,
                  "--reinsert changed: retries an edge gets while what refused it stands (each draws a new random "
                  "point; none with --point midpoint or endpoint, whose retry could only fail again)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--seed", o->m.rsec.seed, "Seed of the random contraction points (rsec, hybrid), cluster sampling (spanner, hybrid) or OMPL's sampling (spars2)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--relax", o->relax,
                  "relaxed: a contraction may leave up to this many neighbours of u and v unjoined to the new vertex "
                  "(when its motion is blocked), if each still reaches it within --relax-stretch of its old distance "
                  "(default 2)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--relax-stretch", o->m.rsec.relax_stretch,
                  "relaxed: how much longer an unjoined neighbour's shortest path to the new vertex may be than its "
                  "old one to u or v (>= 1)")
      ->capture_default_str();
  cmd->add_option("--max-stretch", o->m.rsec.max_stretch,
                  "rsec, hybrid, relaxed: stretch guard. A contraction may lengthen the shortest path between two of "
                  "the new vertex's neighbours by a factor s only while s times the stretch already spent around it "
                  "stays within this bound (>= 1; default: no guard)");
  cmd->add_option("--window", o->m.rsec.window,
                  "rsec: attempts evaluated ahead of the commit (default: 8 per thread, 1 with one thread); any size "
                  "gives the same roadmap")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--target-compression", o->m.rsec.target_compression, "Stop once this compression factor is reached");
  cmd->add_option("--profile", o->profile,
                  "rsec, hybrid, relaxed: write where the attempts went as JSON here: attempts and contractions by try "
                  "number; attempts, collision checks, distance queries and seconds by outcome (exact at --threads "
                  "1); what changed before an edge that had failed was contracted");
  cmd->add_option("--max-seconds", o->max_seconds, "rsec, hybrid, spars2: stop after this many seconds");
  addCertificatesOption(*cmd, o->m.rsec.certificates);
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  cmd->callback([&run, o] { run = [o] { return sparsify(*o); }; });
}

}  // namespace rsec::app
