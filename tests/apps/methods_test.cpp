// The registry of sparsification methods: every method's settings convert
// to and from text and JSON through its declared parameters; the methods
// beyond the paper's two keep their promises: the hybrid RSEC's against the
// original roadmap, SPARS2 a valid roadmap that a seed fixes.
#include "methods/method.h"

#include <gtest/gtest.h>

#include <map>
#include <thread>

#include "rsec/core/prm_star.h"
#include "rsec/core/roadmap_check.h"
#include "rsec/core/settings_error.h"
#include "rsec/core/spars2.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"
#include "roadmaps.h"

namespace rsec::app {
namespace {

const TbbExecutor kTbb;

// `method` with `params` (name -> text) over its defaults.
Settings settingsOf(const std::string& method, const std::map<std::string, std::string>& params) {
  const Method& m = methodNamed(method);
  Settings s = m.defaults();
  for (const auto& [name, text] : params) m.set(s, name, text);
  return s;
}

TEST(Methods, EverySettingRoundTripsThroughItsRecord) {
  for (const Method& m : methods()) {
    SCOPED_TRACE(m.name());
    const Settings d = m.defaults();
    const nlohmann::json j = m.toJson(d);
    EXPECT_EQ(j["method"], m.name());
    EXPECT_EQ(m.toJson(m.fromJson(j)), j);
    for (const auto& p : m.params()) {
      // redraws and repair_queries are recorded only where they matter (below).
      const bool conditional = p.name == "redraws" || p.name == "repair_queries";
      EXPECT_EQ(j.contains(p.name), p.recorded && m.text(d, p.name).has_value() && !conditional) << p.name;
      if (!p.choices.empty()) {
        EXPECT_THROW(settingsOf(m.name(), {{p.name, "nonsense"}}), SettingsError);
      }
    }
  }
  const Settings s = settingsOf("rsec", {{"drift", "0.080"}, {"reinsert", "changed"}, {"redraws", "3"}});
  const nlohmann::json j = rsecMethod().toJson(s);
  EXPECT_EQ(j["drift"], 0.08);
  EXPECT_EQ(j["redraws"], 3);  // recorded under the changed rule only
  EXPECT_EQ(rsecMethod().text(rsecMethod().fromJson(j), "redraws"), "3");
  const nlohmann::json trained = rsecMethod().toJson(settingsOf("rsec", {{"repair_stretch", "1.2"}, {"repair_queries", "300"}}));
  EXPECT_EQ(trained["repair_queries"], 300);
  EXPECT_EQ(rsecMethod().text(rsecMethod().fromJson(trained), "repair_queries"), "300");
  // Files of earlier versions recorded the rule as a flag.
  EXPECT_EQ(rsecMethod().text(rsecMethod().fromJson({{"reinsert", true}}), "reinsert"), "paper");
}

TEST(Methods, AParameterTheMethodLacksOrABadValueIsNamed) {
  const auto refusal = [](const std::string& method, const std::string& param, const std::string& text) {
    try {
      settingsOf(method, {{param, text}});
    } catch (const SettingsError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("rsec", "k", "3").find("k: the rsec method has no such parameter"), std::string::npos);
  EXPECT_NE(refusal("spanner", "k", "-1").find("k: not a whole number"), std::string::npos);
  EXPECT_NE(refusal("rsec", "drift", "x").find("drift: not a number"), std::string::npos);
  EXPECT_NE(refusal("rsec", "heuristic", "best").find("heuristic: unknown 'best'"), std::string::npos);
  EXPECT_EQ(refusal("relaxed", "relax", "3"), "accepted");
  Settings relaxed = settingsOf("relaxed", {{"relax", "0"}});
  EXPECT_THROW(methodNamed("relaxed").validate(relaxed), SettingsError);  // the relaxed method relaxes
}

TEST(Methods, SeriesAndPlaceAlongTheCurveComeFromTheSweep) {
  const Settings hybrid = settingsOf("hybrid", {{"spanner_k", "3"}, {"drift", "0.04"}, {"max_stretch", "1.5"}});
  EXPECT_EQ(methodNamed("hybrid").series(hybrid), "hybrid k=3 deg_sum guard 1.5");
  EXPECT_EQ(methodNamed("hybrid").along(hybrid), 0.04);
  EXPECT_EQ(rsecMethod().series(settingsOf("rsec", {{"reinsert", "changed"}})), "RSEC deg_sum changed");
  EXPECT_EQ(spannerMethod().along(settingsOf("spanner", {{"k", "6"}})), 6);
}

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

  static Sparsified run(const std::string& method, const std::map<std::string, std::string>& params) {
    return methodNamed(method).run(settingsOf(method, params), *original_, {*easy_, kTbb});
  }
};

TEST_F(Sparsifiers, HybridKeepsProvenanceAndTheDriftBound) {
  const Sparsified out = run("hybrid", {{"spanner_k", "3"}, {"drift", "0.08"}});
  ASSERT_TRUE(out.rsec);
  EXPECT_LT(out.facts["spanner_edges"].get<std::size_t>(), original_->edgeCount());  // the spanner stage removed edges
  EXPECT_GT(out.rsec->contractions, 0u);
  EXPECT_LT(out.roadmap.vertexCount(), original_->vertexCount() / 2);
  EXPECT_EQ(out.roadmap.originalCount(), original_->vertexCount());
  // Ancestors partition the original vertices, each within the drift bound
  // of its contracted vertex; every edge is collision-free.
  const auto problems = checkRoadmap(*easy_, out.roadmap, kTbb, {true, 0.08 * easy_->diagonal()});
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST_F(Sparsifiers, HybridWithKOneIsRsec) {
  const Sparsified rsec = run("rsec", {{"drift", "0.04"}});
  test::expectIdentical(rsec.roadmap, run("hybrid", {{"drift", "0.04"}, {"spanner_k", "1"}}).roadmap);  // k = 1 keeps every edge
}

TEST_F(Sparsifiers, Spars2IsValidAndFixedByItsSeed) {
  const std::map<std::string, std::string> params{{"max_failures", "100"}, {"sparse_delta", "0.3"}, {"seed", "7"}};
  const Sparsified a = run("spars2", params);
  EXPECT_GT(a.roadmap.vertexCount(), 3u);
  EXPECT_GT(a.roadmap.edgeCount(), 2u);
  EXPECT_GT(a.collision_checks, 0u);
  EXPECT_EQ(a.counters["spars2_stopped_by_time"], false);
  // OMPL's motion checks agree with our local planner's: its edges pass ours.
  const auto problems = checkRoadmap(*easy_, a.roadmap, kTbb);
  EXPECT_TRUE(problems.empty()) << problems.front();
  test::expectIdentical(a.roadmap, run("spars2", params).roadmap);
  auto other = params;
  other["seed"] = "8";
  EXPECT_NE(test::structureDigest(a.roadmap), test::structureDigest(run("spars2", other).roadmap));
}

// OMPL's seed is process-wide; SPARS2 runs side by side still give each
// seed's roadmap.
TEST_F(Sparsifiers, Spars2RunsSideBySideAsAlone) {
  const auto params = [](int seed) {
    return std::map<std::string, std::string>{{"max_failures", "60"}, {"sparse_delta", "0.3"}, {"seed", std::to_string(seed)}};
  };
  std::vector<Roadmap> alone, together(3);
  for (int seed : {1, 2, 3}) alone.push_back(run("spars2", params(seed)).roadmap);
  std::vector<std::thread> threads;
  for (int seed : {1, 2, 3})
    threads.emplace_back([&, seed] { together[seed - 1] = run("spars2", params(seed)).roadmap; });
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
