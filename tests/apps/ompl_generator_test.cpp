// `--generator ompl` against OMPL's own timed solve() on the built-in
// cubicles, whose mesh makes collision checks most of the time, so that
// phases by checks (three to one) and by time (two to one) build alike:
// the edge count within 15 % and the degree histogram close. Where the
// checks are cheap the two part (docs/OMPL.md measures each built-in).
#include <gtest/gtest.h>

#include "common/generation.h"
#include "ompl_planners.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

TEST(OmplGenerator, BuildsWhatOmplsSolveBuildsOnABuiltInMesh) {
  const Scenario s = loadScenario("cubicles");
  PrmSettings prm;
  prm.vertices = 1000;
  const SerialExecutor serial;
  const auto ours = app::generateRoadmap(app::Generator::OmplPrmStar, s, prm, serial);
  const Roadmap theirs = test::omplsPrmStar(s, s.start, s.goal, 1000, 1, true);
  EXPECT_EQ(ours.generator, "ompl_prmstar");
  EXPECT_EQ(ours.parameters.at("planner"), "ompl-prmstar");
  EXPECT_NEAR(static_cast<double>(ours.roadmap.edgeCount()) / static_cast<double>(theirs.edgeCount()), 1.0, 0.15)
      << ours.roadmap.edgeCount() << " against " << theirs.edgeCount();
  EXPECT_LT(test::degreeHistogramDistance(ours.roadmap, theirs), 0.15);
}

// Bugtrap's cheap checks make OMPL's timed solve() grow 6.4 checks per
// expansion check where the defaults grow 3 (docs/OMPL.md): a smaller
// expansion budget gives fewer chain vertices, hence a denser roadmap, and
// the file records the budgets that made it.
TEST(OmplGenerator, TheExpansionBudgetShapesTheRoadmapAndIsRecorded) {
  const Scenario s = loadScenario("bugtrap");
  PrmSettings prm;
  prm.vertices = 1000;
  const SerialExecutor serial;
  const auto standard = app::generateRoadmap(app::Generator::OmplPrmStar, s, prm, serial);
  const app::OmplPhases timed_like{60000, 7500};
  const auto fewer = app::generateRoadmap(app::Generator::OmplPrmStar, s, prm, serial, {}, timed_like);
  EXPECT_EQ(standard.parameters.at("expansion_checks"), 20000);
  EXPECT_EQ(fewer.parameters.at("expansion_checks"), 7500);
  EXPECT_EQ(fewer.parameters.at("growth_checks"), 60000);
  EXPECT_GT(fewer.roadmap.edgeCount(), standard.roadmap.edgeCount() * 11 / 10)
      << fewer.roadmap.edgeCount() << " against " << standard.roadmap.edgeCount();
  EXPECT_THROW(app::generateRoadmap(app::Generator::Rsec, s, prm, serial, {}, timed_like), SettingsError);
}

}  // namespace
}  // namespace rsec
