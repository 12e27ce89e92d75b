// rsec evaluate: path degradation, compression and connectivity of sparse
// roadmaps against their original, on the same seeded queries.
#include <cstdio>
#include <limits>
#include <memory>

#include "common/commands.h"
#include "common/json_records.h"
#include "common/roadmap_files.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/ompl/path_simplifier.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string original;
  std::vector<std::string> sparse;
  std::size_t queries = 150, connectivity = 1000;
  std::uint64_t seed = 1;
  std::optional<std::string> json;
  CertificateMode certificates = CertificateMode::Auto;
  bool simplify = false;
  unsigned query_k = 0;
  QueryProtocol protocol = QueryProtocol::Joined;
};

nlohmann::json describe(const std::string& file, const RoadmapInfo& info) {
  return {{"file", file},
          {"generator", info.generator},
          {"parameters", nlohmann::json::parse(info.parameters, nullptr, false)},
          {"seed", info.seed}};
}

// OMPL's PathSimplifier, in the scenario's space.
template <class Sc>
BasicPathRefiner<typename Sc::State> refinerOf(const Options& o, const Sc& scenario) {
  return o.simplify ? simplifyingRefiner(scenario, o.seed) : BasicPathRefiner<typename Sc::State>();
}

// Every sparse roadmap against the original, in the scenario's space.
template <class Sc>
int evaluateIn(const Options& o, const Sc& scenario, const BasicStoredRoadmap<typename Sc::Roadmap>& original) {
  if (o.json) checkOutputs({*o.json}, scenario.files);
  std::vector<BasicStoredRoadmap<typename Sc::Roadmap>> sparse;  // all read before any work
  for (const std::string& file : o.sparse) sparse.push_back(loadStoredRoadmap(file, scenario));
  const TbbExecutor executor;
  const auto queries = drawQueries(scenario, o.queries, o.seed);
  const auto samples = drawConnectivitySamples(scenario, o.connectivity, o.seed);
  const auto refine = refinerOf(o, scenario);
  const VertexPairs pairs = drawVertexPairs(original.roadmap.originalCount(), o.queries, o.seed);
  const auto evaluateOne = [&](const typename Sc::Roadmap& g) {
    return evaluateRoadmap(scenario, g, queries, samples, executor, o.certificates, refine, o.query_k, pairs);
  };
  const RoadmapEvaluation base = evaluateOne(original.roadmap);
  nlohmann::json report{{"scenario", scenario.name},   {"queries", o.queries},
                        {"protocol", toString(o.protocol)}, {"connectivity_samples", o.connectivity},
                        {"seed", o.seed},               {"query_k", o.query_k},
                        {"original", describe(o.original, original.info)}};
  report["original"]["evaluation"] = toJson(base);
  std::printf("path lengths under the %s protocol\n", toString(o.protocol).c_str());
  std::printf("%-32s %7s %8s %11s %11s %10s %8s %8s %8s %8s %8s %9s %9s\n", "roadmap", "|V|", "|E|", "compression",
              "degradation", "mean ratio", "p95", "worst", "long", "joins", "answered", "connects", "query ms");
  const auto row = [](const std::string& name, const RoadmapEvaluation& e, const Comparison& c) {
    char joins[16] = "-";
    if (c.join_excess_share) std::snprintf(joins, sizeof joins, "%.0f%%", 100 * *c.join_excess_share);
    std::printf("%-32s %7zu %8zu %11.2f %11.4f %10.4f %8.4f %8.4f %8.4f %8s %7.1f%% %8.1f%% %9.3f\n", name.c_str(),
                e.vertices, e.edges, c.compression, c.path_degradation, c.mean_query_ratio, c.p95_query_ratio,
                c.worst_query_ratio, c.worst_long_query_ratio, joins, 100 * e.answered_share, 100 * e.connectivity,
                1e3 * e.mean_query_seconds);
  };
  row(o.original, base, compare(base, base, o.protocol));
  for (std::size_t i = 0; i < o.sparse.size(); ++i) {
    const std::string& file = o.sparse[i];
    RoadmapEvaluation e = evaluateOne(sparse[i].roadmap);
    e.joined_alike_lengths =
        joinedAlikeLengths(scenario, original.roadmap, sparse[i].roadmap, queries, executor, o.certificates, o.query_k);
    const Comparison c = compare(base, e, o.protocol);
    row(file, e, c);
    auto entry = describe(file, sparse[i].info);
    entry["evaluation"] = toJson(e);
    entry["comparison"] = toJson(c);
    for (const auto& name : queryProtocolNames()) {
      entry["by_protocol"][name] = toJson(compare(base, e, parseQueryProtocol(name)));
      entry["by_protocol"][name].erase("queries");
    }
    if (o.simplify) {
      const Comparison simplified = compareRefined(base, e);
      row(file + " simplified", e, simplified);
      entry["simplified_comparison"] = toJson(simplified);
    }
    report["sparse"].push_back(entry);
  }
  if (o.json) writeFileAtomically(*o.json, report.dump(2) + "\n");
  std::printf("evaluated %zu roadmap(s) against %s on %zu queries and %zu connectivity samples%s\n", o.sparse.size(),
              o.original.c_str(), o.queries, o.connectivity, o.json ? (" -> " + *o.json).c_str() : "");
  return 0;
}

// Every sparse roadmap must be of the original's scenario: refused before
// any work, from the files' headers.
void requireOneScenario(const Options& o) {
  const RoadmapHeader original = loadRoadmapHeader(o.original);
  for (const std::string& file : o.sparse) requireSameScenario(original.info, o.original, loadRoadmapHeader(file).info, file);
}

int evaluate(const Options& o) {
  if (o.json) {
    std::vector<std::string> inputs = o.sparse;
    inputs.push_back(o.original);
    checkOutputs({*o.json}, inputs);
  }
  requireOneScenario(o);
  return withStoredRoadmap(o.original, std::nullopt, [&](const auto& scenario, const auto& original) {
    return evaluateIn(o, scenario, original);
  });
}

}  // namespace

void addEvaluateCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "evaluate",
      "Compare sparse roadmaps with their original: path degradation (ratio of mean shortest-path lengths over the "
      "queries both answer), mean, 95th percentile and worst per-query ratio (and the worst among queries at least the median length: long; every query's lengths in the JSON), the share of "
      "the excess length that joining where the sparse path joins already costs (joins: the rest is the stretch of "
      "crossing the sparse roadmap), compression factor (6|V|+3|E|), answered share, "
      "connectivity and query time. Queries connect as OMPL's PRM does: to the k nearest vertices (k as PRM* for "
      "the roadmap's size) whose straight motion is valid");
  cmd->add_option("--original", o->original, "The original roadmap (.h5)")->required();
  cmd->add_option("--sparse", o->sparse, "A sparse roadmap to compare (repeatable)");
  cmd->add_option("--query-k", o->query_k,
                  "How many nearest vertices a query state may join (0, the default: PRM*'s k for each roadmap's "
                  "size, as OMPL's PRM; the same k for every roadmap otherwise, e.g. the original's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option_function<std::string>(
         "--protocol", [o](const std::string& v) { o->protocol = parseQueryProtocol(v); },
         "How a query's length is counted: joined (random valid states joined as OMPL's PRM joins them, the joins "
         "counted: what a user planning with the roadmap gets), graph (the same queries, counted inside the graph "
         "from the path's first roadmap vertex to its last) or vertices (pairs of random original vertices, each "
         "answered from the vertex it was contracted into, counted inside the graph). The JSON has every "
         "protocol's figures under by_protocol")
      ->check(CLI::IsMember(queryProtocolNames()))
      ->default_str("joined");
  cmd->add_option("--queries", o->queries, "Random query pairs (of valid states, or of original vertices)")
      ->check(wholeNumber() & CLI::Range(std::size_t{1}, std::numeric_limits<std::size_t>::max()))
      ->capture_default_str();
  cmd->add_option("--connectivity", o->connectivity, "Random valid states for the connectivity share")
      ->check(wholeNumber() & CLI::Range(std::size_t{1}, std::numeric_limits<std::size_t>::max()))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of queries and samples (the same for every roadmap)")
      ->check(wholeNumber())
      ->capture_default_str();
  addCertificatesOption(*cmd, o->certificates);
  cmd->add_flag("--simplify", o->simplify,
                "Also compare the paths as a user runs them: every roadmap's path of a query simplified by OMPL's "
                "PathSimplifier (simplifyMax, the same seed for the query in every roadmap); a second row per "
                "sparse roadmap and simplified_comparison in the JSON. The raw ratio (the paper's) stays first");
  cmd->add_option("--json", o->json, "Write every figure and the inputs' parameters as JSON here");
  cmd->callback([&run, o] { run = [o] { return evaluate(*o); }; });
}

}  // namespace rsec::app
