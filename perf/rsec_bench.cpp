// RSEC: is_contractible serially and speculatively on real neighbour sets of a
// dense cubicles roadmap, and a whole sparsification at 1 and all threads.
//   RSEC_DENSE_ROADMAP=cubicles-dense.h5 RSEC_NORMAL_ROADMAP=cubicles-normal.h5 build/perf/rsec_bench
// Without the files, smaller roadmaps of the same density are generated first.
#include <benchmark/benchmark.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "prm_star.h"
#include "roadmap_h5.h"
#include "rsec.h"
#include "scenario_file.h"
#include "tbb_executor.h"

namespace rsec::perf {
namespace {

const TbbExecutor kTbb;
const SerialExecutor kSerial;

const Scenario& cubicles() {
  static const Scenario s = loadScenario("cubicles");
  return s;
}

Roadmap roadmapFrom(const char* env, std::size_t n, std::optional<unsigned> k) {
  if (const char* path = std::getenv(env)) return loadRoadmap(path).roadmap;
  PrmSettings st;
  st.vertices = n;
  st.k = k;
  return PrmStar(cubicles(), st, kTbb).build();
}

const Roadmap& dense() {
  static const Roadmap g = roadmapFrom("RSEC_DENSE_ROADMAP", 3000, 100);
  return g;
}

const Roadmap& normal() {
  static const Roadmap g = roadmapFrom("RSEC_NORMAL_ROADMAP", 5000, std::nullopt);
  return g;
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

void BM_IsContractible(benchmark::State& state) {
  const bool speculative = state.range(0) != 0;
  const Roadmap& g = dense();
  const LocalPlanner planner(cubicles().space, *cubicles().world);
  const ContractibilityChecker checker(planner, speculative ? static_cast<const Executor&>(kTbb) : kSerial,
                                       1.6 * cubicles().workspaceDiagonal());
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
  state.counters["motions_skipped"] = static_cast<double>(stats.motions_skipped) / state.iterations();
  state.counters["threads"] = speculative ? tbb::info::default_concurrency() : 1;
}
BENCHMARK(BM_IsContractible)->ArgName("speculative")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SparsifyNormalCubicles(benchmark::State& state) {
  const int threads = state.range(0) ? static_cast<int>(state.range(0)) : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  RsecSettings st;
  st.drift = 1.6;
  RsecStats stats;
  std::size_t vertices = 0;
  for (auto _ : state) {
    Rsec rsec(cubicles(), st, kTbb);
    vertices = arena.execute([&] { return rsec.run(normal()); }).vertexCount();
    stats = rsec.stats();
  }
  state.counters["threads"] = threads;
  state.counters["vertices_after"] = static_cast<double>(vertices);
  state.counters["collision_checks"] = static_cast<double>(stats.collision_checks);
  state.counters["attempts"] = static_cast<double>(stats.attempts);
}
BENCHMARK(BM_SparsifyNormalCubicles)->Arg(1)->Arg(0)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace rsec::perf

BENCHMARK_MAIN();
