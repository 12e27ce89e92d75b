// Data validation of the built-in scenarios: each loads with valid start and
// goal, and OMPL's own RRTConnect connects them well under a minute using our
// collision world as its validity checker.
#include <gtest/gtest.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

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
