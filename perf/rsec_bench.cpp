// RSEC throughput on real roadmaps of cubicles: is_contractible serially and
// speculatively on a dense roadmap's neighbour sets, a clearance query
// asked outright and bounded, and whole
// sparsifications of a dense and a normal roadmap at 1 and all threads, with
// safety certificates off and on. Each reports wall time, collision checks,
// distance queries, peak memory and a per-attempt breakdown.
//   build/apps/rsec generate -s cubicles --setting dense -o cubicles-dense.h5
//   build/apps/rsec generate -s cubicles -o cubicles-normal.h5
//   RSEC_DENSE_ROADMAP=cubicles-dense.h5 RSEC_NORMAL_ROADMAP=cubicles-normal.h5
//     build/perf/rsec_bench --benchmark_repetitions=3
// Without the files, a 3,000-vertex roadmap of the dense one's degree (k = 100)
// and a normal 5,000-vertex one are generated first.
#include <benchmark/benchmark.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <fstream>
#include <limits>
#include <string>

#include "rsec/core/prm/prm_star.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/world/certificates.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::perf {
namespace {

const TbbExecutor kTbb;
const SerialExecutor kSerial;

const Scenario& cubicles() {
  static const Scenario s = loadScenario("cubicles");
  return s;
}

const Scenario& bugtrap() {
  static const Scenario s = loadScenario("bugtrap");
  return s;
}

Roadmap roadmapFrom(const Scenario& scenario, const char* env, std::size_t n, std::optional<unsigned> k) {
  if (const char* path = std::getenv(env)) return loadRoadmap(path).roadmap;
  PrmSettings st;
  st.vertices = n;
  st.k = k;
  return PrmStar(scenario, st, kTbb).build();
}

const Roadmap& dense() {
  static const Roadmap g = roadmapFrom(cubicles(), "RSEC_DENSE_ROADMAP", 3000, 100);
  return g;
}

const Roadmap& normal() {
  static const Roadmap g = roadmapFrom(cubicles(), "RSEC_NORMAL_ROADMAP", 5000, std::nullopt);
  return g;
}

// Bugtrap's attempts fail on a motion (at d = 0.16, 458 k of 484 k), where
// cubicles' mostly fail the drift bound: the benchmark of the motion checks.
const Roadmap& denseTrap() {
  static const Roadmap g = roadmapFrom(bugtrap(), "RSEC_BUGTRAP_ROADMAP", 3000, 100);
  return g;
}

// The process's peak resident set since the last reset, in MiB (Linux).
void resetPeakMemory() { std::ofstream("/proc/self/clear_refs") << "5"; }
double peakMemoryMiB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

struct Contraction {
  VertexId u, v;
  State p;
};

// Random edges of the dense roadmap, each with a random point along it.
const std::vector<Contraction>& contractions() {
  static const std::vector<Contraction> all = [] {
    Rng rng(1);
    std::vector<Contraction> out;
    const Roadmap& g = dense();
    while (out.size() < 300) {
      const VertexId u = static_cast<VertexId>(rng() % g.idBound());
      if (!g.alive(u) || g.degree(u) == 0) continue;
      const VertexId v = g.neighbors(u)[rng() % g.degree(u)].id;
      out.push_back({u, v, SE3Space::interpolate(g.state(u), g.state(v), uniform01(rng))});
    }
    return out;
  }();
  return all;
}

// One attempt's motions, serially or from a shared cursor on all threads
// (certificates off: this measures the speculation alone).
void BM_IsContractible(benchmark::State& state) {
  const bool speculative = state.range(0) != 0;
  const Roadmap& g = dense();
  const LocalPlanner planner(cubicles().space, *cubicles().world);
  const ContractibilityChecker checker(planner, speculative ? static_cast<const Executor&>(kTbb) : kSerial,
                                       1.6 * cubicles().diagonal());
  const auto& queries = contractions();
  const std::vector<double> radius(g.idBound(), 0.0);
  CheckStats stats;
  int contractible = 0;
  for (auto _ : state)
    for (const auto& q : queries)
      contractible += checker.check(g, {radius, {}}, {q.u, q.v, q.p}, stats).result == CheckResult::Contractible;
  state.counters["queries"] = static_cast<double>(queries.size());
  state.counters["contractible_share"] = static_cast<double>(contractible) / state.iterations() / queries.size();
  state.counters["motion_checks"] = static_cast<double>(stats.motion_checks) / state.iterations();
  state.counters["threads"] = speculative ? tbb::info::default_concurrency() : 1;
}
BENCHMARK(BM_IsContractible)->ArgName("speculative")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// A clearance at the certificates' slack, asked outright or only up to half
// the edge's displacement bound (what a clearance at the middle of that
// edge's motion can use), at the valid contraction points above.
void BM_Clearance(benchmark::State& state) {
  const bool bounded = state.range(0) != 0;
  const CollisionWorld& world = *cubicles().world;
  const Roadmap& g = dense();
  std::vector<std::pair<State, double>> queries;
  for (const auto& q : contractions())
    if (world.isValid(q.p)) queries.emplace_back(q.p, world.displacementBound(g.state(q.u), g.state(q.v)) / 2);
  const double unbounded = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (auto _ : state)
    for (const auto& [p, half] : queries) sum += world.clearanceLowerBound(p, kCertificateSlack, bounded ? half : unbounded);
  state.counters["queries"] = static_cast<double>(queries.size());
  state.counters["mean_clearance"] = sum / static_cast<double>(state.iterations() * queries.size());
}
BENCHMARK(BM_Clearance)->ArgName("bounded")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// A whole sparsification, or its start up to `target_compression`: args
// (drift in thousandths, threads or 0 for all, certificates).
void sparsify(benchmark::State& state, const Scenario& scenario, const Roadmap& original,
              std::optional<double> target_compression = {}) {
  const int threads = state.range(1) ? static_cast<int>(state.range(1)) : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  RsecSettings st;
  st.drift = static_cast<double>(state.range(0)) / 1000.0;
  st.certificates = state.range(2) ? CertificateMode::On : CertificateMode::Off;
  st.target_compression = target_compression;
  RsecStats stats;
  std::size_t vertices = 0;
  resetPeakMemory();
  for (auto _ : state) {
    Rsec rsec(scenario, st, kTbb);
    vertices = arena.execute([&] { return rsec.run(original); }).vertexCount();
    stats = rsec.stats();
  }
  const auto& c = stats.checks;
  state.counters["threads"] = threads;
  state.counters["vertices_after"] = static_cast<double>(vertices);
  state.counters["collision_checks"] = static_cast<double>(stats.collision_checks);
  state.counters["distance_queries"] = static_cast<double>(stats.distance_queries);
  state.counters["peak_MiB"] = peakMemoryMiB();
  state.counters["attempts"] = static_cast<double>(stats.attempts);
  state.counters["contractions"] = static_cast<double>(stats.contractions);
  state.counters["fail_drift"] = static_cast<double>(c.drift_failures);
  state.counters["drift_scans"] = static_cast<double>(c.drift_scans);
  state.counters["fail_point"] = static_cast<double>(c.point_failures);
  state.counters["fail_motion"] = static_cast<double>(c.motion_failures);
  state.counters["motions"] = static_cast<double>(c.motion_checks);
  state.counters["wasted_motions"] = static_cast<double>(stats.wasted_motion_checks);
}

void BM_SparsifyDense(benchmark::State& state) { sparsify(state, cubicles(), dense()); }
void BM_SparsifyNormal(benchmark::State& state) { sparsify(state, cubicles(), normal()); }
// The whole run takes hours; its start, up to compression 1.05, is the same kind of work.
void BM_SparsifyBugtrap(benchmark::State& state) { sparsify(state, bugtrap(), denseTrap(), 1.05); }
BENCHMARK(BM_SparsifyDense)
    ->ArgNames({"drift_x1000", "threads", "certificates"})
    ->ArgsProduct({{10, 40, 160}, {1, 0}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_SparsifyNormal)
    ->ArgNames({"drift_x1000", "threads", "certificates"})
    ->ArgsProduct({{40}, {1, 0}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_SparsifyBugtrap)
    ->ArgNames({"drift_x1000", "threads", "certificates"})
    ->ArgsProduct({{160}, {1, 0}, {1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace rsec::perf

BENCHMARK_MAIN();
