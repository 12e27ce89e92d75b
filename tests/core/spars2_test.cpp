// OMPL's SPARStwo on an rsec scenario: a roadmap whose edges pass rsec's
// own local planner, fixed by its seed; nonsense settings refused.
#include "rsec/core/ompl/spars2.h"

#include <gtest/gtest.h>

#include "roadmaps.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/graph/roadmap_check.h"
#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;

TEST(Spars2, ItsEdgesPassOurPlannerAndItsSeedFixesIt) {
  const Scenario s = test::flatWorld({{{-0.5, -6, -1}, {0.5, 6, 1}}});
  Spars2Settings st;
  st.max_failures = 100, st.sparse_delta = 0.3, st.seed = 7;
  Spars2Stats stats;
  const Roadmap a = spars2Roadmap(s, st, &stats);
  EXPECT_GT(a.vertexCount(), 3u);
  EXPECT_GT(a.edgeCount(), 2u);
  EXPECT_GT(stats.collision_checks, 0u);
  EXPECT_FALSE(stats.stopped_by_time);
  const auto problems = checkRoadmap(s, a, kSerial);
  EXPECT_TRUE(problems.empty()) << problems.front();
  test::expectIdentical(a, spars2Roadmap(s, st));
  st.seed = 8;
  EXPECT_NE(test::structureDigest(a), test::structureDigest(spars2Roadmap(s, st)));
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
}  // namespace rsec
