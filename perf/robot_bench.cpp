// What a robot state costs, on the built-in Panda before its shelf: forward
// kinematics, a validity check (every link against the world, the checked
// link pairs against each other) and a clearance, on uniform random states.
// The baseline for the joint-space roadmaps.
//   build/perf/robot_bench --benchmark_repetitions=3   (RSEC_BENCH_SCENARIO: a robot .cfg)
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "rsec/io/scenario_file.h"

namespace rsec::perf {
namespace {

const RobotScenario& scenario() {
  const char* name = std::getenv("RSEC_BENCH_SCENARIO");
  static const RobotScenario s = loadRobotScenario(name ? name : "panda_shelf");
  return s;
}

// A fixed set of states, so every benchmark and repetition sees the same.
const std::vector<JointState>& states() {
  static const std::vector<JointState> all = [] {
    Rng rng(1);
    std::vector<JointState> v;
    for (int i = 0; i < 1024; ++i) v.push_back(scenario().space.sampleUniform(rng));
    return v;
  }();
  return all;
}

template <typename Op>
void perState(benchmark::State& state, Op&& op) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(op(states()[i++ % states().size()]));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_RobotForwardKinematics(benchmark::State& state) {
  perState(state, [](const JointState& q) { return scenario().world->robot().linkPoses(q); });
}

void BM_RobotIsValid(benchmark::State& state) {
  perState(state, [](const JointState& q) { return scenario().world->isValid(q); });
  state.counters["link_pairs"] = static_cast<double>(scenario().world->selfPairs().size());
}

void BM_RobotClearance(benchmark::State& state) {
  perState(state, [](const JointState& q) { return scenario().world->clearance(q); });
}

BENCHMARK(BM_RobotForwardKinematics);
BENCHMARK(BM_RobotIsValid);
BENCHMARK(BM_RobotClearance);

}  // namespace
}  // namespace rsec::perf

BENCHMARK_MAIN();
