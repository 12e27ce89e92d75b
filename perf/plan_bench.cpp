// Query throughput side by side, in one run, on the same roadmaps and
// queries: rsec's querier (what `rsec plan --query-file` runs: each end joined to
// its k nearest vertices by valid motions, the goal to the start when it is
// among them, A*) at one thread, and OMPL's
// og::PRM seeded with the same roadmap through PlannerDataStorage (what
// `rsec export --ompl` writes), solving each query (clearQuery, then solve
// until its first solution). Counters: queries per second per core, the
// share answered and the mean length (rsec's metric). rsec also runs with each
// certificate mode fixed.
//   RSEC_BENCH_ORIGINAL=dense.h5 RSEC_BENCH_SPARSE=sparse.h5 build/perf/plan_bench --benchmark_repetitions=3
// (RSEC_BENCH_QUERIES: how many, default 100; the scenario is the one the files record; both
// planners get each roadmap's largest component, which OMPL 1.5's PRM needs.)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/io/ompl_files.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"

namespace rsec::perf {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct Loaded {
  StoredRoadmap stored;
  Scenario scenario;
  std::vector<Query> queries;
  std::string archive;  // the roadmap as `rsec export --ompl` writes it
};

const Loaded* loaded(const char* env) {
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  const char* path = std::getenv(env);
  if (!path) return nullptr;
  auto& slot = cache[env];
  if (!slot) {
    StoredRoadmap stored = loadRoadmap(path);
    // OMPL 1.5's PRM throws on a seeded roadmap of several components (ompl#1112): both use the largest.
    stored.roadmap = largestComponent(stored.roadmap);
    Scenario scenario = loadScenario(stored.info.scenario_path.empty() ? stored.info.scenario : stored.info.scenario_path);
    const char* n = std::getenv("RSEC_BENCH_QUERIES");
    auto queries = drawQueries(scenario, n ? std::stoul(n) : 100, 9);
    const std::string archive = (std::filesystem::temp_directory_path() / (std::string(env) + ".ompl")).string();
    exportPlannerData(archive, stored.roadmap, scenario);
    slot.reset(new Loaded{std::move(stored), std::move(scenario), std::move(queries), archive});
  }
  return slot.get();
}

void report(benchmark::State& state, const Loaded& in, std::size_t answered, double length) {
  const double n = static_cast<double>(in.queries.size());
  state.counters["queries_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["answered_share"] = static_cast<double>(answered) / n;
  state.counters["mean_length"] = answered ? length / static_cast<double>(answered) : 0.0;
  state.counters["vertices"] = static_cast<double>(in.stored.roadmap.vertexCount());
  state.counters["edges"] = static_cast<double>(in.stored.roadmap.edgeCount());
}

void BM_RsecPlan(benchmark::State& state, const char* env, CertificateMode certificates) {
  const Loaded* in = loaded(env);
  if (!in) return state.SkipWithError((std::string(env) + " is not set").c_str());
  const SerialExecutor serial;
  const RoadmapQuerier querier(in->scenario, in->stored.roadmap, serial, certificates);
  const CheckCounts built = querier.counts();  // the vertices' clearances, up front
  std::size_t answered = 0;
  double length = 0;
  for (auto _ : state) {
    answered = 0, length = 0;
    for (const Query& q : in->queries)
      if (const auto path = querier.planStates(q)) ++answered, length += pathLength(*path);
  }
  report(state, *in, answered, length);
  // What a query costs in the world's calls: the joining motions' checks and clearances.
  const double queries = static_cast<double>(in->queries.size() * state.iterations());
  const CheckCounts used = querier.counts();
  state.counters["collision_checks_per_query"] = static_cast<double>(used.collision - built.collision) / queries;
  state.counters["distance_queries_per_query"] = static_cast<double>(used.distance - built.distance) / queries;
}

void BM_OmplSeededPrm(benchmark::State& state, const char* env) {
  const Loaded* in = loaded(env);
  if (!in) return state.SkipWithError((std::string(env) + " is not set").c_str());
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto si = ompl_bridge::omplSpaceFor(in->scenario);
  ob::PlannerData data(si);
  ob::PlannerDataStorage().load(in->archive.c_str(), data);
  og::PRM prm(data);
  prm.setProblemDefinition(std::make_shared<ob::ProblemDefinition>(si));
  prm.setup();
  std::size_t answered = 0;
  double length = 0;
  for (auto _ : state) {
    answered = 0, length = 0;
    for (const Query& q : in->queries) {
      prm.clearQuery();
      auto pdef = std::make_shared<ob::ProblemDefinition>(si);
      ob::ScopedState<> a(si), b(si);
      ompl_bridge::toOmpl(q.start, a.get()), ompl_bridge::toOmpl(q.goal, b.get());
      pdef->setStartAndGoalStates(a, b);
      prm.setProblemDefinition(pdef);
      try {
        // Seeded, PRM answers from its roadmap at once where it can; it grows only while it cannot.
        if (prm.solve(ob::timedPlannerTerminationCondition(1.0)) != ob::PlannerStatus::EXACT_SOLUTION) continue;
      } catch (const ompl::Exception&) {  // ompl#1112 on a disconnected roadmap
        continue;
      }
      std::vector<State> path;
      for (const auto* s : pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
        path.push_back(ompl_bridge::fromOmpl(s));
      ++answered, length += pathLength(path);
    }
  }
  report(state, *in, answered, length);
}

BENCHMARK_CAPTURE(BM_RsecPlan, original, "RSEC_BENCH_ORIGINAL", CertificateMode::Auto)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RsecPlan, sparse, "RSEC_BENCH_SPARSE", CertificateMode::Auto)->Unit(benchmark::kMillisecond)->UseRealTime();
// The fixed certificate modes beside auto: what the stretch cutoff tuner leaves on the table for queries.
BENCHMARK_CAPTURE(BM_RsecPlan, original_certs_on, "RSEC_BENCH_ORIGINAL", CertificateMode::On)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RsecPlan, original_certs_off, "RSEC_BENCH_ORIGINAL", CertificateMode::Off)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RsecPlan, sparse_certs_on, "RSEC_BENCH_SPARSE", CertificateMode::On)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RsecPlan, sparse_certs_off, "RSEC_BENCH_SPARSE", CertificateMode::Off)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_OmplSeededPrm, original, "RSEC_BENCH_ORIGINAL")->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_OmplSeededPrm, sparse, "RSEC_BENCH_SPARSE")->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace rsec::perf

BENCHMARK_MAIN();
