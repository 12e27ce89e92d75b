// The methods beyond the paper's two: the hybrid keeps RSEC's promises
// against the original roadmap, SPARS2 gives a valid roadmap that a seed
// fixes.
#include "sparsifiers.h"

#include <gtest/gtest.h>

#include <thread>

#include "rsec/core/prm_star.h"
#include "rsec/core/roadmap_check.h"
#include "rsec/core/settings_error.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"
#include "roadmaps.h"

namespace rsec::app {
namespace {

const TbbExecutor kTbb;

class Sparsifiers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    easy_ = std::make_unique<Scenario>(loadScenario("easy"));
    PrmSettings prm;
    prm.vertices = 600;
    original_ = std::make_unique<Roadmap>(PrmStar(*easy_, prm, kTbb).build());
  }
  static void TearDownTestSuite() { easy_.reset(), original_.reset(); }
  static inline std::unique_ptr<Scenario> easy_;
  static inline std::unique_ptr<Roadmap> original_;
};

TEST_F(Sparsifiers, HybridKeepsProvenanceAndTheDriftBound) {
  MethodSettings m;
  m.method = Method::Hybrid;
  m.spanner.k = 3;
  m.rsec.drift = 0.08;
  const Sparsified out = sparsifyWith(m, *easy_, *original_, kTbb);
  ASSERT_TRUE(out.rsec);
  EXPECT_LT(out.spanner_edges, original_->edgeCount());  // the spanner stage removed edges
  EXPECT_GT(out.rsec->contractions, 0u);
  EXPECT_LT(out.roadmap.vertexCount(), original_->vertexCount() / 2);
  EXPECT_EQ(out.roadmap.originalCount(), original_->vertexCount());
  // Ancestors partition the original vertices, each within the drift bound
  // of its contracted vertex; every edge is collision-free.
  const auto problems = checkRoadmap(*easy_, out.roadmap, kTbb, {true, 0.08 * easy_->workspaceDiagonal()});
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_EQ(out.parameters["method"], "hybrid");
  EXPECT_EQ(out.parameters["spanner_k"], 3);
  EXPECT_EQ(out.parameters["spanner_edges"], out.spanner_edges);
}

TEST_F(Sparsifiers, HybridWithKOneIsRsec) {
  MethodSettings m;
  m.method = Method::Rsec;
  m.rsec.drift = 0.04;
  const Sparsified rsec = sparsifyWith(m, *easy_, *original_, kTbb);
  m.method = Method::Hybrid;
  m.spanner.k = 1;  // the spanner keeps every edge
  test::expectIdentical(rsec.roadmap, sparsifyWith(m, *easy_, *original_, kTbb).roadmap);
}

TEST_F(Sparsifiers, Spars2IsValidAndFixedByItsSeed) {
  MethodSettings m;
  m.method = Method::Spars2;
  m.spars2.max_failures = 100;
  m.spars2.sparse_delta = 0.3;
  m.spars2.seed = 7;
  const Sparsified a = sparsifyWith(m, *easy_, *original_, kTbb);
  ASSERT_TRUE(a.spars2);
  EXPECT_GT(a.roadmap.vertexCount(), 3u);
  EXPECT_GT(a.roadmap.edgeCount(), 2u);
  EXPECT_GT(a.spars2->collision_checks, 0u);
  EXPECT_FALSE(a.spars2->stopped_by_time);
  // OMPL's motion checks agree with our local planner's: its edges pass ours.
  const auto problems = checkRoadmap(*easy_, a.roadmap, kTbb);
  EXPECT_TRUE(problems.empty()) << problems.front();
  test::expectIdentical(a.roadmap, sparsifyWith(m, *easy_, *original_, kTbb).roadmap);
  m.spars2.seed = 8;
  EXPECT_NE(test::structureDigest(a.roadmap), test::structureDigest(sparsifyWith(m, *easy_, *original_, kTbb).roadmap));
}

// OMPL's seed is process-wide; SPARS2 runs side by side still give each
// seed's roadmap.
TEST_F(Sparsifiers, Spars2RunsSideBySideAsAlone) {
  MethodSettings m;
  m.method = Method::Spars2;
  m.spars2.max_failures = 60;
  m.spars2.sparse_delta = 0.3;
  std::vector<Roadmap> alone, together(3);
  for (std::uint64_t seed : {1, 2, 3}) {
    m.spars2.seed = seed;
    alone.push_back(sparsifyWith(m, *easy_, *original_, kTbb).roadmap);
  }
  std::vector<std::thread> threads;
  for (std::uint64_t seed : {1, 2, 3})
    threads.emplace_back([&, seed, m]() mutable {
      m.spars2.seed = seed;
      together[seed - 1] = sparsifyWith(m, *easy_, *original_, kTbb).roadmap;
    });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < alone.size(); ++i) test::expectIdentical(alone[i], together[i]);
}

TEST(Spars2Settings, RefusesNonsense) {
  const auto refused = [](auto change) {
    Spars2Settings s;
    change(s);
    EXPECT_THROW(s.validate(), SettingsError);
  };
  refused([](Spars2Settings& s) { s.stretch = 1.0; });
  refused([](Spars2Settings& s) { s.sparse_delta = 0; });
  refused([](Spars2Settings& s) { s.dense_delta = s.sparse_delta; });
  refused([](Spars2Settings& s) { s.max_failures = 0; });
  refused([](Spars2Settings& s) { s.seed = 0; });
  refused([](Spars2Settings& s) { s.seed = 1ULL << 32; });
}

}  // namespace
}  // namespace rsec::app
