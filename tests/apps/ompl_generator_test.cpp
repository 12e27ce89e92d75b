// `--generator ompl` against OMPL's own timed solve() on the built-in
// cubicles with FCL's own check of its meshes, as OMPL.app makes it, which
// makes collision checks most of the time, so that phases by checks (three
// to one) and by time (two to one) build alike: the edge count within 15 %
// and the degree histogram close. Where the checks are cheap the two part
// (docs/OMPL.md): rsec's own world answers most states from its distance
// grid, so OMPL's timed solve() with it as the checker splits otherwise.
#include <gtest/gtest.h>

#include "common/generation.h"
#include "fcl_traversals.h"
#include "ompl_planners.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/world/detail/fcl_models.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

// fcl::collide of the scenario's robot and environment meshes, nothing before it.
ompl::base::StateValidityCheckerFn fclsOwnCheck(const char* scenario) {
  const ScenarioFile f = parseScenarioFile(resolveScenarioPath(scenario));
  const ScenarioMeshes meshes = loadScenarioMeshes(f);
  auto robot = std::make_shared<detail::BvhModel>(), environment = std::make_shared<detail::BvhModel>();
  detail::buildBvh(*robot, meshes.robot);
  detail::buildBvh(*environment, meshes.world);
  return [robot, environment, volume = f.volume](const ompl::base::State* st) {
    const State s = ompl_bridge::fromOmpl(st);
    return volume.contains(s.t) && !test::fclInContact(*robot, test::poseOf(s), *environment, fcl::Transform3d::Identity());
  };
}

TEST(OmplGenerator, BuildsWhatOmplsSolveBuildsOnABuiltInMesh) {
  const Scenario s = loadScenario("cubicles");
  PrmSettings prm;
  prm.vertices = 1000;
  const SerialExecutor serial;
  const auto ours = app::generateRoadmap(app::Generator::OmplPrmStar, s, prm, serial);
  const Roadmap theirs = test::omplsPrmStar(s, s.start, s.goal, 1000, 1, true, fclsOwnCheck("cubicles"));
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
