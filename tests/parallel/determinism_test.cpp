// Parallel code gives the same answer as serial code: the same seed yields the
// same roadmap whatever the thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "roadmaps.h"
#include "threads.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/ompl/path_simplifier.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/spanner/spanner.h"
#include "rsec/core/contraction/stretch_repair.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;
const TbbExecutor kTbb;

using test::expectIdentical;
using test::withThreads;

class Parallel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scenario_ = std::make_unique<Scenario>(loadScenario("cubicles")); }
  static void TearDownTestSuite() { scenario_.reset(); }
  static const Scenario& scenario() { return *scenario_; }
  static Roadmap prm(const Executor& ex, std::size_t n = 400, std::uint64_t seed = 1,
                     PrmConnect connect = PrmConnect::KNearest) {
    PrmSettings st;
    st.vertices = n;
    st.seed = seed;
    st.connect = connect;
    return PrmStar(scenario(), st, ex).build();
  }
  static inline std::unique_ptr<Scenario> scenario_;
};

TEST(ParallelExecutor, ConcurrencyIsTheThreadLimitInForce) {
  withThreads(1, [] { EXPECT_EQ(kTbb.concurrency(), 1); });
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_EQ(kTbb.concurrency(), 1);
}

TEST_F(Parallel, PrmStarIsTheSameAtAnyThreadCount) {
  const Roadmap serial = prm(kSerial);
  EXPECT_GT(serial.edgeCount(), 2000u);
  for (int threads : {1, 2, 4}) {
    SCOPED_TRACE(threads);
    expectIdentical(serial, withThreads(threads, [] { return prm(kTbb); }));
  }
}

TEST_F(Parallel, OmplConnectedPrmStarIsTheSameAtAnyThreadCount) {
  const Roadmap serial = prm(kSerial, 400, 1, PrmConnect::Ompl);
  EXPECT_GT(serial.edgeCount(), 2000u);
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    expectIdentical(serial, withThreads(threads, [] { return prm(kTbb, 400, 1, PrmConnect::Ompl); }));
  }
}

TEST_F(Parallel, RsecIsTheSameAtAnyThreadCountAndWindow) {
  const Roadmap original = prm(kSerial, 150);
  for (auto [seed, order, rule] :
       {std::tuple{1, EdgeOrder::DegSum, Reinsertion::Paper}, {2, EdgeOrder::DegSum, Reinsertion::Changed},
        {3, EdgeOrder::Compressibility, Reinsertion::Paper}, {4, EdgeOrder::Fifo, Reinsertion::Changed},
        {5, EdgeOrder::Clearance, Reinsertion::Paper}}) {
    RsecSettings st;
    st.drift = 0.2;
    st.seed = static_cast<std::uint64_t>(seed);
    st.order = order;
    st.reinsert = rule;
    const Roadmap serial = Rsec(scenario(), st, kSerial).run(original);
    for (int threads : {2, 4})
      for (std::size_t window : {1, 3, 32}) {
        SCOPED_TRACE(testing::Message() << "seed " << seed << ", " << toString(order) << ", " << toString(rule) << ", threads " << threads
                                        << ", window " << window);
        st.window = window;
        expectIdentical(serial, withThreads(threads, [&] { return Rsec(scenario(), st, kTbb).run(original); }));
      }
  }
}

// The motion clearance order learns each new edge's clearances in parallel:
// a smaller roadmap, as each motion costs tens of clearance queries.
TEST_F(Parallel, RsecInTheMotionClearanceOrderIsTheSameAtAnyThreadCountAndWindow) {
  const Roadmap original = prm(kSerial, 80);
  RsecSettings st;
  st.drift = 0.2;
  st.order = EdgeOrder::MotionClearance;
  const Roadmap serial = Rsec(scenario(), st, kSerial).run(original);
  for (std::size_t window : {1, 32}) {
    SCOPED_TRACE(window);
    st.window = window;
    expectIdentical(serial, withThreads(2, [&] { return Rsec(scenario(), st, kTbb).run(original); }));
  }
}

// The relaxed checker's blocked set and the guard's parallel searches.
TEST_F(Parallel, RelaxedAndGuardedRsecAreTheSameAtAnyThreadCountAndWindow) {
  const Roadmap original = prm(kSerial, 150);
  RsecSettings st;
  st.drift = 0.2;
  st.relax = 2;
  st.max_stretch = 1.3;
  const Roadmap serial = Rsec(scenario(), st, kSerial).run(original);
  for (int threads : {2, 4})
    for (std::size_t window : {1, 32}) {
      SCOPED_TRACE(testing::Message() << "threads " << threads << ", window " << window);
      st.window = window;
      expectIdentical(serial, withThreads(threads, [&] { return Rsec(scenario(), st, kTbb).run(original); }));
    }
}

TEST_F(Parallel, StretchRepairIsTheSameAtAnyThreadCount) {
  const Roadmap original = prm(kSerial, 400);
  RsecSettings st;
  st.drift = 0.16;
  const Roadmap contracted = Rsec(scenario(), st, kSerial).run(original);
  const StretchRepairSettings repair{.stretch = 1.1, .training_queries = 40, .seed = st.seed};
  const Roadmap serial = repairStretch(scenario(), original, contracted, kSerial, repair);
  for (int threads : {2, 4})
    expectIdentical(serial, withThreads(threads, [&] {
                      return repairStretch(scenario(), original, contracted, kTbb, repair);
                    }));
}

TEST_F(Parallel, SpeculativeAndSerialCheckersAgreeOnEveryQuery) {
  const Roadmap g = prm(kSerial, 300, 9);
  const LocalPlanner planner(scenario().space, *scenario().world);
  const double drift = 0.05 * scenario().diagonal();
  const ContractibilityChecker serial(planner, kSerial, drift), speculative(planner, kTbb, drift);
  const std::vector<double> radius(g.idBound(), 0.0);  // an original vertex is its own only ancestor
  Rng rng(3);
  int contractible = 0, blocked = 0;
  for (int q = 0; q < 300; ++q) {
    const VertexId u = static_cast<VertexId>(rng() % g.idBound());
    if (g.degree(u) == 0) continue;
    const VertexId v = g.neighbors(u)[rng() % g.degree(u)].id;
    const Candidate c{u, v, SE3Space::interpolate(g.state(u), g.state(v), uniform01(rng))};
    CheckStats s1, s2, s3;
    const Verdict first = serial.check(g, {radius, {}}, c, s1);
    const CheckResult a = first.result;
    const Verdict second = withThreads(2, [&] { return speculative.check(g, {radius, {}}, c, s2); });
    ASSERT_EQ(a, second.result) << "query " << q;
    ASSERT_EQ(first.blocker.has_value(), a == CheckResult::MotionBlocked);
    ASSERT_EQ(first.blocker, second.blocker) << "query " << q;  // the first blocked in order, at any thread count
    // A suspect checked first (a random neighbour of u) changes no answer.
    const VertexId suspect = g.neighbors(u)[rng() % g.degree(u)].id;
    ASSERT_EQ(a, withThreads(2, [&] { return speculative.check(g, {radius, {}}, c, s3, suspect).result; }));
    contractible += a == CheckResult::Contractible;
    blocked += a == CheckResult::MotionBlocked;
  }
  EXPECT_GT(contractible, 10);  // both answers occur
  EXPECT_GT(blocked, 10);
}

// The lowest failing piece, whatever the timing: pieces that fail, some
// slowly, some cancelled half-way.
TEST(ParallelExecutor, FirstFailureIsTheSerialOne) {
  Rng rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + rng() % 40;
    std::vector<int> work(n);  // < 0: fails after |work| spins, else passes after it
    for (auto& w : work) w = static_cast<int>(rng() % 2000) * (rng() % 5 == 0 ? -1 : 1);
    const auto pred = [&](std::size_t i, const std::atomic<bool>& cancelled) {
      volatile int sink = 0;
      for (int k = 0; k < std::abs(work[i]); ++k) {
        if (cancelled.load(std::memory_order_relaxed)) return false;
        sink = sink + k;
      }
      return work[i] >= 0;
    };
    const auto serial = kSerial.firstFailure(n, pred);
    for (int threads : {2, 4})
      ASSERT_EQ(serial, withThreads(threads, [&] { return kTbb.firstFailure(n, pred); })) << trial << " " << threads;
  }
}

// The threads meet a fresh world, whose distance grid fills as they go.
TEST_F(Parallel, ManyThreadsCheckingOneWorldAgreeWithOne) {
  std::vector<State> states(20000);
  Rng rng(11);
  for (auto& s : states) s = scenario().space.sampleUniform(rng);
  std::vector<char> serial(states.size()), parallel(states.size());
  std::vector<double> serial_clearance(states.size()), parallel_clearance(states.size());
  const double enough = scenario().space.diagonal() / 50;
  for (std::size_t i = 0; i < states.size(); ++i) {
    serial[i] = scenario().world->isValid(states[i]);
    serial_clearance[i] = scenario().world->clearanceLowerBound(states[i], 0.5, enough);
  }
  const Scenario fresh = loadScenario("cubicles");
  withThreads(4, [&] {
    kTbb.forEach(states.size(), [&](std::size_t i) {
      parallel[i] = fresh.world->isValid(states[i]);
      parallel_clearance[i] = fresh.world->clearanceLowerBound(states[i], 0.5, enough);
    });
  });
  EXPECT_EQ(serial, parallel);
  EXPECT_EQ(serial_clearance, parallel_clearance);
}

TEST_F(Parallel, EvaluationIsTheSameAtAnyThreadCount) {
  const Roadmap g = prm(kSerial, 200);
  const Roadmap sparse = baswanaSenSpanner(g, {3, 1});
  const auto queries = drawQueries(scenario(), 20, 4);
  const auto samples = drawConnectivitySamples(scenario(), 50, 4);
  const auto serial = compare(evaluateRoadmap(scenario(), g, queries, samples, kSerial),
                              evaluateRoadmap(scenario(), sparse, queries, samples, kSerial));
  for (int threads : {2, 4}) {
    const auto parallel = withThreads(threads, [&] {
      return compare(evaluateRoadmap(scenario(), g, queries, samples, kTbb),
                     evaluateRoadmap(scenario(), sparse, queries, samples, kTbb));
    });
    EXPECT_EQ(parallel.path_degradation, serial.path_degradation);
    EXPECT_EQ(parallel.worst_query_ratio, serial.worst_query_ratio);
    EXPECT_EQ(parallel.common_answered, serial.common_answered);
  }
  EXPECT_GT(serial.common_answered, 10u);
}

// OMPL's simplifier repairs a smoothing that left the path invalid with a
// sampler drawn from OMPL's process-wide seed: in parallel, every simplified
// length must still be the serial one.
TEST_F(Parallel, SimplifiedEvaluationIsTheSameAtAnyThreadCount) {
  const Roadmap g = prm(kSerial, 400);
  const auto queries = drawQueries(scenario(), 40, 5);
  const PathRefiner refine = simplifyingRefiner(scenario(), 5);
  const auto serial = evaluateRoadmap(scenario(), g, queries, {}, kSerial, CertificateMode::Auto, refine);
  for (int threads : {2, 4})
    for (int repeat = 0; repeat < 2; ++repeat) {
      const auto parallel = withThreads(
          threads, [&] { return evaluateRoadmap(scenario(), g, queries, {}, kTbb, CertificateMode::Auto, refine); });
      EXPECT_EQ(parallel.refined_lengths, serial.refined_lengths) << threads << " threads";
    }
  EXPECT_GT(std::ranges::count_if(serial.refined_lengths, [](const auto& l) { return l.has_value(); }), 20);
}

TEST_F(Parallel, RoadmapCheckFindsNothingOnAParallelRoadmap) {
  const Roadmap g = withThreads(2, [] { return prm(kTbb, 300); });
  EXPECT_TRUE(checkRoadmap(scenario(), g, kTbb).empty());
}

}  // namespace
}  // namespace rsec
