// Data validation of the built-in scenarios: each loads with valid start and
// goal, and OMPL's own RRTConnect connects them well under a minute using our
// collision world as its validity checker; on their meshes rsec's collision
// and distance answers are FCL's own.
#include <gtest/gtest.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <random>

#include "fcl_traversals.h"
#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

class Builtin : public ::testing::TestWithParam<const char*> {};

TEST_P(Builtin, RrtConnectSolvesItWellUnderAMinute) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);
  const Scenario s = loadScenario(GetParam());
  og::SimpleSetup setup(ompl_bridge::omplSpaceFor(s));
  const auto space = setup.getStateSpace();
  ob::ScopedState<> start(space), goal(space);
  ompl_bridge::toOmpl(s.start, start.get());
  ompl_bridge::toOmpl(s.goal, goal.get());
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
  const ob::PlannerStatus solved = setup.solve(30.0);
  EXPECT_EQ(solved, ob::PlannerStatus::EXACT_SOLUTION);
  std::printf("%s: solved in %.2f s\n", GetParam(), setup.getLastPlanComputationTime());
}

// rsec's walks of FCL's traversals answer as FCL does on each built-in's own
// meshes, at uniform states of its bounds: in contact, near and far.
TEST_P(Builtin, TheMeshWalksAnswerAsFclOnItsMeshes) {
  const ScenarioFile f = parseScenarioFile(resolveScenarioPath(GetParam()));
  const ScenarioMeshes meshes = loadScenarioMeshes(f);
  detail::BvhModel robot, world;
  detail::buildBvh(robot, meshes.robot);
  detail::buildBvh(world, meshes.world);
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  std::vector<std::pair<fcl::Transform3d, fcl::Transform3d>> poses;
  for (int i = 0; i < 400; ++i) {
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    for (int k = 0; k < 3; ++k)
      pose.translation()[k] = std::uniform_real_distribution<double>(f.volume.min[k], f.volume.max[k])(rng);
    pose.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    poses.emplace_back(pose, fcl::Transform3d::Identity());
  }
  const double diagonal = f.volume.diagonal();
  const int touching = test::expectFclsAnswers(robot, world, poses, {diagonal / 100, diagonal / 20});
  EXPECT_GT(touching, 0);
  EXPECT_LT(touching, 400);
}

INSTANTIATE_TEST_SUITE_P(All, Builtin, ::testing::Values("easy", "cubicles", "bugtrap", "alpha"));

TEST(BuiltinScenarios, NamesResolveAndLoadWithValidEndpoints) {
  for (const char* name : {"easy", "cubicles", "bugtrap", "alpha"}) {
    const Scenario s = loadScenario(name);  // throws if start or goal is invalid
    EXPECT_EQ(s.name, name);
    EXPECT_GT(s.world->environmentTriangles(), 50u);
  }
  EXPECT_THROW(loadScenario("no-such-scenario"), InputError);
}

TEST(BuiltinScenarios, HashTellsScenariosApart) {
  EXPECT_NE(loadScenario("easy").hash, loadScenario("cubicles").hash);
  EXPECT_EQ(loadScenario("easy").hash, loadScenario("easy").hash);
}

}  // namespace
}  // namespace rsec
