// The attempt profile: each committed attempt tallied by try and outcome,
// and what had changed before an edge that failed was contracted.
#include "rsec/core/contraction/attempt_profile.h"

#include <gtest/gtest.h>

#include "rsec/core/contraction/rsec.h"
#include "rsec/core/prm/prm_star.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

// A path 0 - 1 - 2 - 3.
Roadmap path() {
  Roadmap g;
  for (double x : {0.0, 1.0, 2.0, 3.0}) g.addVertex(at(x, 0));
  for (VertexId i = 0; i < 3; ++i) g.addEdge(i, i + 1);
  return g;
}

TEST(AttemptProfile, TalliesOutcomesAndWhatChangedBeforeAContraction) {
  Roadmap g = path();
  AttemptProfile profile;
  AttemptRecord blocked{.u = 1, .v = 2, .tries = 0, .result = CheckResult::MotionBlocked, .blocker = 3};
  blocked.collision_checks = 10;
  profile.record(g, blocked);
  profile.record(g, AttemptRecord{.u = 0, .v = 1, .tries = 0, .result = CheckResult::DriftViolated});
  // Edge (1, 2) again, its suspect 3 blocking again.
  profile.record(g, AttemptRecord{.u = 1, .v = 2, .tries = 1, .suspect = 3, .result = CheckResult::MotionBlocked,
                                  .blocker = 3});
  // Then contracted while its blocker still stands.
  const VertexId p = g.contract(1, 2, at(1.5, 0));
  profile.record(g, AttemptRecord{.u = 1, .v = 2, .tries = 2, .contracted = true, .p = p});
  EXPECT_EQ(profile.byTry().at(0).attempts, 2u);
  EXPECT_EQ(profile.byTry().at(1).attempts, 1u);
  EXPECT_EQ(profile.byTry().at(2).contracted, 1u);
  EXPECT_EQ(profile.cost(AttemptProfile::kOtherBlocked).attempts, 1u);
  EXPECT_EQ(profile.cost(AttemptProfile::kOtherBlocked).collision_checks, 10u);
  EXPECT_EQ(profile.cost(AttemptProfile::kSuspectBlocked).attempts, 1u);
  EXPECT_EQ(profile.cost(AttemptProfile::kDrift).attempts, 1u);
  EXPECT_EQ(profile.changed(AttemptProfile::kBlockerStayed), 1u);
  EXPECT_EQ(profile.changed(AttemptProfile::kBlockerGone), 0u);
  // (0, 1) failed and never contracted, but its end 1 is gone: it has no say.
  EXPECT_EQ(profile.neverContracted(g)[AttemptProfile::kDrift], 0u);
  EXPECT_STREQ(AttemptProfile::name(AttemptProfile::kSuspectBlocked), "blocked_by_the_suspect");
}

TEST(AttemptProfile, ARunsTallyIsItsStats) {
  const Scenario s = test::flatWorld({{{-0.5, -6, -1}, {0.5, 6, 1}}});
  const SerialExecutor serial;
  PrmSettings prm;
  prm.vertices = 150;
  const Roadmap original = PrmStar(s, prm, serial).build();
  RsecSettings st;
  st.drift = 0.1;
  AttemptProfile profile;
  Rsec rsec(s, st, serial);
  rsec.run(original, {}, [&](const Roadmap& g, const AttemptRecord& a) { profile.record(g, a); });
  std::uint64_t attempts = 0, contracted = 0;
  for (const auto& [tries, t] : profile.byTry()) attempts += t.attempts, contracted += t.contracted;
  EXPECT_EQ(attempts, rsec.stats().attempts);
  EXPECT_EQ(contracted, rsec.stats().contractions);
  EXPECT_GT(contracted, 0u);
}

}  // namespace
}  // namespace rsec
