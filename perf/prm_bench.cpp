// PRM* construction side by side, in one run on the same scenario: our
// builder at 1 thread and at all threads, with safety certificates off and
// on, and OMPL's PRMstar growing a roadmap of the same vertex count (OMPL's
// PRM* is serial). Same roadmap either way; checks_per_thread_s is the rate
// at which each thread checks states (compare it with OMPL's at 1 thread).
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

const Scenario& scenario() {
  static const Scenario s = loadScenario(envOr("RSEC_BENCH_SCENARIO", "cubicles"));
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
    PrmStar prm(scenario(), settings, executor);
    const Roadmap g = arena.execute([&] { return prm.build(); });
    edges = g.edgeCount();
    checks += prm.stats().collision_checks;
    distances += prm.stats().distance_queries;
    seconds += prm.stats().seconds;
  }
  report(state, edges, checks, seconds, threads, distances);
}
BENCHMARK(BM_RsecPrmStar)
    ->ArgNames({"threads", "certificates"})
    ->ArgsProduct({{1, 0}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

void BM_OmplPrmStar(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::atomic<std::uint64_t> counted{0};
  const auto si = omplSpaceFor(scenario(), &counted);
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
BENCHMARK(BM_OmplPrmStar)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace rsec::perf

BENCHMARK_MAIN();
