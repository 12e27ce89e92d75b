// PRM* construction side by side, in one run on the same scenario: our
// builder at 1 thread and at all threads, with safety certificates off and
// on, and OMPL's PRMstar growing a roadmap of the same vertex count (OMPL's
// PRM* is serial). Same roadmap either way; checks_per_thread_s is the rate
// at which each thread checks states (compare it with OMPL's at 1 thread).
// A robot's scenario (RSEC_BENCH_SCENARIO=panda_shelf) runs both in its
// joint space with the same FCL robot world, and RSEC on the roadmap built
// (BM_RsecSparsify, at RSEC_BENCH_DRIFT, default 0.16).
//   build/perf/prm_bench --benchmark_repetitions=3   (RSEC_BENCH_SCENARIO, RSEC_BENCH_VERTICES, RSEC_BENCH_K)
// Pin 1-thread runs (taskset -c 0, then -c 1): the two cores of this machine
// kind differ by up to 1.5x.
#include <benchmark/benchmark.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/util/Console.h>

#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::perf {
namespace {

using ompl_bridge::omplSpaceFor;

std::string envOr(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

std::string scenarioName() { return envOr("RSEC_BENCH_SCENARIO", "cubicles"); }

template <class Sc>
const Sc& scenario() {
  static const Sc s = [] {
    if constexpr (std::is_same_v<Sc, RobotScenario>) return loadRobotScenario(scenarioName());
    else return loadScenario(scenarioName());
  }();
  return s;
}

std::size_t vertices() { return std::stoul(envOr("RSEC_BENCH_VERTICES", "5000")); }

void report(benchmark::State& state, std::size_t edges, std::uint64_t checks, double seconds_total, int threads,
            std::uint64_t distances = 0) {
  const double iterations = static_cast<double>(state.iterations());
  state.counters["threads"] = threads;
  state.counters["vertices"] = static_cast<double>(vertices());
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["collision_checks"] = static_cast<double>(checks) / iterations;
  state.counters["distance_queries"] = static_cast<double>(distances) / iterations;
  state.counters["checks_per_thread_s"] = static_cast<double>(checks) / seconds_total / threads;
  state.counters["edges_per_s"] = benchmark::Counter(static_cast<double>(edges) * iterations, benchmark::Counter::kIsRate);
  state.counters["wall_s"] = seconds_total / iterations;
}

template <class Sc>
void BM_RsecPrmStar(benchmark::State& state) {
  const int threads = state.range(0) ? static_cast<int>(state.range(0)) : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  const TbbExecutor executor;
  PrmSettings settings;
  settings.vertices = vertices();
  if (const char* k = std::getenv("RSEC_BENCH_K")) settings.k = static_cast<unsigned>(std::stoul(k));
  settings.certificates = state.range(1) ? CertificateMode::On : CertificateMode::Off;
  std::size_t edges = 0;
  std::uint64_t checks = 0, distances = 0;
  double seconds = 0;
  for (auto _ : state) {
    BasicPrmStar<Sc> prm(scenario<Sc>(), settings, executor);
    const auto g = arena.execute([&] { return prm.build(); });
    edges = g.edgeCount();
    checks += prm.stats().collision_checks;
    distances += prm.stats().distance_queries;
    seconds += prm.stats().seconds;
  }
  report(state, edges, checks, seconds, threads, distances);
}

template <class Sc>
void BM_OmplPrmStar(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::atomic<std::uint64_t> counted{0};
  const auto si = omplSpaceFor(scenario<Sc>(), &counted);
  std::size_t edges = 0;
  std::uint64_t checks = 0;
  double seconds = 0;
  for (auto _ : state) {
    ompl::geometric::PRMstar prm(si);
    prm.setProblemDefinition(std::make_shared<ompl::base::ProblemDefinition>(si));
    prm.setup();
    const auto checks0 = counted.load();
    const rsec::Stopwatch clock;
    const std::size_t target = vertices();
    prm.growRoadmap(ompl::base::PlannerTerminationCondition([&] { return prm.milestoneCount() >= target; }));
    seconds += clock.seconds();
    checks += counted.load() - checks0;
    edges = prm.edgeCount();
  }
  report(state, edges, checks, seconds, 1);
}

// RSEC at all threads on the PRM* roadmap of the vertex count (built once, outside the timing).
template <class Sc>
void BM_RsecSparsify(benchmark::State& state) {
  const TbbExecutor executor;
  PrmSettings prm;
  prm.vertices = vertices();
  static const auto g = BasicPrmStar<Sc>(scenario<Sc>(), prm, executor).build();
  RsecSettings settings;
  settings.drift = std::stod(envOr("RSEC_BENCH_DRIFT", "0.16"));
  std::size_t edges = 0;
  std::uint64_t checks = 0;
  double seconds = 0;
  for (auto _ : state) {
    BasicRsec<Sc> rsec(scenario<Sc>(), settings, executor);
    const rsec::Stopwatch clock;
    const auto sparse = rsec.run(g);
    seconds += clock.seconds();
    edges = sparse.edgeCount();
    checks += rsec.stats().collision_checks;
    state.counters["sparse_vertices"] = static_cast<double>(sparse.vertexCount());
  }
  report(state, edges, checks, seconds, tbb::info::default_concurrency());
}

template <class Sc>
void registerAll() {
  benchmark::RegisterBenchmark("BM_RsecPrmStar", BM_RsecPrmStar<Sc>)
      ->ArgNames({"threads", "certificates"})
      ->ArgsProduct({{1, 0}, {0, 1}})
      ->Unit(benchmark::kSecond)
      ->Iterations(1)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_OmplPrmStar", BM_OmplPrmStar<Sc>)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
  if constexpr (std::is_same_v<Sc, RobotScenario>)
    benchmark::RegisterBenchmark("BM_RsecSparsify", BM_RsecSparsify<Sc>)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
}

}  // namespace
}  // namespace rsec::perf

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (rsec::isRobotScenario(rsec::perf::scenarioName())) rsec::perf::registerAll<rsec::RobotScenario>();
  else rsec::perf::registerAll<rsec::Scenario>();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
