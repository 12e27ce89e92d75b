// The registry of sparsification methods: every method's settings convert
// to and from text and JSON through its declared parameters, within their
// ranges; one spelling means one thing; the stages compose with a
// contracting method as running them after it does; the methods beyond the
// paper's two keep their promises: the hybrid RSEC's against the original
// roadmap, SPARS2 a valid roadmap that a seed fixes.
#include "rsec/sparsify/method.h"

#include <gtest/gtest.h>

#include <map>
#include <thread>

#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/spanner/spanner.h"
#include "rsec/core/ompl/spars2.h"
#include "rsec/core/contraction/stretch_repair.h"
#include "rsec/sparsify/registry.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"
#include "method_settings.h"
#include "roadmaps.h"

namespace rsec::sparsify {
namespace {

const TbbExecutor kTbb;

using test::refusal;
using test::settingsOf;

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
  const nlohmann::json j = methodNamed("rsec").toJson(s);
  EXPECT_EQ(j["drift"], 0.08);
  EXPECT_EQ(j["redraws"], 3);  // recorded under the changed rule only
  EXPECT_EQ(methodNamed("rsec").text(methodNamed("rsec").fromJson(j), "redraws"), "3");
  const nlohmann::json trained = methodNamed("rsec").toJson(settingsOf("rsec", {{"repair_stretch", "1.2"}, {"repair_queries", "300"}}));
  EXPECT_EQ(trained["repair_queries"], 300);
  EXPECT_EQ(methodNamed("rsec").text(methodNamed("rsec").fromJson(trained), "repair_queries"), "300");
  // Files of earlier versions recorded the rule as a flag.
  EXPECT_EQ(methodNamed("rsec").text(methodNamed("rsec").fromJson({{"reinsert", true}}), "reinsert"), "paper");
}

TEST(Methods, AParameterTheMethodLacksOrABadValueIsNamed) {
  EXPECT_NE(refusal("rsec", "k", "3").find("k: the rsec method has no such parameter"), std::string::npos);
  EXPECT_NE(refusal("spanner", "k", "-1").find("k: not a whole number"), std::string::npos);
  EXPECT_NE(refusal("rsec", "drift", "x").find("drift: not a number"), std::string::npos);
  EXPECT_NE(refusal("rsec", "heuristic", "best").find("heuristic: unknown 'best'"), std::string::npos);
  EXPECT_EQ(refusal("relaxed", "relax", "3"), "accepted");
  EXPECT_THROW(settingsOf("relaxed", {{"relax", "0"}}), SettingsError);  // the relaxed method relaxes
}

TEST(Methods, ANumberOutsideItsDeclaredRangeIsNamedWithTheRange) {
  EXPECT_EQ(refusal("rsec", "drift", "1.5"), "drift: 1.5 is outside (0, 1]");
  EXPECT_EQ(refusal("rsec", "drift", "0"), "drift: 0.0 is outside (0, 1]");
  EXPECT_EQ(refusal("rsec", "drift", "1"), "accepted");
  EXPECT_EQ(refusal("spanner", "k", "0"), "k: 0 is outside >= 1");
  EXPECT_EQ(refusal("rsec", "repair_stretch", "0.5"), "repair_stretch: 0.5 is outside >= 1");
  EXPECT_EQ(refusal("spars2", "seed", "0"), "seed: 0 is outside [1, 4294967295]");
  // A record read back is held to the same ranges.
  EXPECT_THROW(methodNamed("rsec").fromJson({{"drift", 2.0}}), SettingsError);
}

// Where two methods take the same option, it means the same for both: the
// same parameter, help, type and range (else it is spelt apart, as
// --spanner-seed is from --seed).
TEST(Methods, AnOptionSpellingMeansOneThing) {
  std::map<std::string, const Method::ParamInfo*> first;
  for (const Method& m : methods())
    for (const auto& p : m.params()) {
      SCOPED_TRACE(m.name() + " " + p.option);
      const auto [it, added] = first.try_emplace(p.option, &p);
      if (added) continue;
      EXPECT_EQ(it->second->name, p.name);
      EXPECT_EQ(it->second->help, p.help);
      EXPECT_EQ(it->second->type_name, p.type_name);
      EXPECT_EQ(it->second->range.text(), p.range.text());
    }
  EXPECT_EQ(first.at("--spanner-seed")->help, "Seed of the cluster sampling");
}

TEST(Methods, TheStagesAreTakenByTheContractingMethodsOnly) {
  for (const Method& m : methods()) {
    SCOPED_TRACE(m.name());
    EXPECT_EQ(m.has("repair_stretch"), m.vertices() == VertexKind::Contracts);
    EXPECT_EQ(m.has("repair_queries"), m.vertices() == VertexKind::Contracts);
  }
  Settings queries_alone = settingsOf("rsec", {{"repair_queries", "10"}});  // without a bound to hold them to
  EXPECT_THROW(methodNamed("rsec").validate(queries_alone), SettingsError);
}

TEST(Registry, ANameIsRegisteredOnce) {
  EXPECT_THROW(registerMethod(methods().front()), SettingsError);
  EXPECT_THROW(methodNamed("nonsense"), SettingsError);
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

  static Result run(const std::string& method, const std::map<std::string, std::string>& params) {
    return methodNamed(method).run(settingsOf(method, params), *original_, {*easy_, kTbb});
  }
};

TEST_F(Sparsifiers, HybridKeepsProvenanceAndTheDriftBound) {
  const Result out = run("hybrid", {{"spanner_k", "3"}, {"drift", "0.08"}});
  EXPECT_LT(out.facts["spanner_edges"].get<std::size_t>(), original_->edgeCount());  // the spanner stage removed edges
  EXPECT_GT(out.stats.toJson()["contractions"].get<std::uint64_t>(), 0u);
  EXPECT_LT(out.roadmap.vertexCount(), original_->vertexCount() / 2);
  EXPECT_EQ(out.roadmap.originalCount(), original_->vertexCount());
  // Ancestors partition the original vertices, each within the drift bound
  // of its contracted vertex; every edge is collision-free.
  const auto problems = checkRoadmap(*easy_, out.roadmap, kTbb, {true, 0.08 * easy_->diagonal()});
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST_F(Sparsifiers, HybridWithKOneIsRsec) {
  const Result rsec = run("rsec", {{"drift", "0.04"}});
  test::expectIdentical(rsec.roadmap, run("hybrid", {{"drift", "0.04"}, {"spanner_k", "1"}}).roadmap);  // k = 1 keeps every edge
}

// The repair stage after the contraction is the repair run on the
// contraction's output against the original, with the contraction's seed.
TEST_F(Sparsifiers, TheRepairStageIsTheRepairAfterTheContraction) {
  const Result staged = run("rsec", {{"drift", "0.16"}, {"repair_stretch", "1.2"}, {"repair_queries", "20"}, {"seed", "3"}});
  RsecSettings st;
  st.drift = 0.16, st.seed = 3;
  const Roadmap contracted = Rsec(*easy_, st, kTbb).run(*original_);
  const StretchRepairSettings repair{.stretch = 1.2, .training_queries = 20, .seed = 3};
  test::expectIdentical(staged.roadmap, repairStretch(*easy_, *original_, contracted, kTbb, repair));
  const nlohmann::json stats = staged.stats.toJson();
  EXPECT_TRUE(stats.contains("repair"));
  EXPECT_GT(stats["repair"]["pairs"].get<std::uint64_t>(), 0u);
  // The hybrid's stage measures against the spanner's output, where its contraction starts.
  const Result hybrid = run("hybrid", {{"drift", "0.16"}, {"spanner_k", "3"}, {"repair_stretch", "1.2"}});
  SpannerSettings spanner{3, 1};
  const Roadmap spanned = baswanaSenSpanner(*original_, spanner);
  st.seed = 1;
  const StretchRepairSettings hybrid_repair{.stretch = 1.2, .seed = 1};
  test::expectIdentical(hybrid.roadmap, repairStretch(*easy_, spanned, Rsec(*easy_, st, kTbb).run(spanned), kTbb,
                                                      hybrid_repair));
}

TEST_F(Sparsifiers, Spars2RecordsItsSamples) {
  const Result a = run("spars2", {{"max_failures", "100"}, {"sparse_delta", "0.3"}, {"seed", "7"}});
  EXPECT_GT(a.roadmap.vertexCount(), 3u);
  EXPECT_GT(a.collision_checks, 0u);
  const nlohmann::json stats = a.stats.toJson();
  EXPECT_EQ(stats["spars2_stopped_by_time"], false);
  EXPECT_GT(stats["spars2_samples"].get<std::uint64_t>(), 100u);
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

}  // namespace
}  // namespace rsec::sparsify
