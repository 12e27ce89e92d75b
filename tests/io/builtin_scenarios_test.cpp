// Data validation of the built-in scenarios: each loads with valid start and
// goal, and OMPL's own RRTConnect connects them well under a minute using our
// collision world as its validity checker.
#include <gtest/gtest.h>

#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "input_error.h"
#include "scenario_file.h"

namespace rsec {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

State fromOmpl(const ob::State* s) {
  const auto* se3 = s->as<ob::SE3StateSpace::StateType>();
  const auto& r = se3->rotation();
  State out;
  out.t = {se3->getX(), se3->getY(), se3->getZ()};
  out.q = Eigen::Quaterniond(r.w, r.x, r.y, r.z);
  return out;
}

void toOmpl(const State& s, ob::ScopedState<ob::SE3StateSpace>& out) {
  out->setXYZ(s.t.x(), s.t.y(), s.t.z());
  auto& r = out->rotation();
  r.x = s.q.x(), r.y = s.q.y(), r.z = s.q.z(), r.w = s.q.w();
}

class Builtin : public ::testing::TestWithParam<const char*> {};

TEST_P(Builtin, RrtConnectSolvesItWellUnderAMinute) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);
  const Scenario s = loadScenario(GetParam());
  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) bounds.setLow(i, s.space.bounds().min[i]), bounds.setHigh(i, s.space.bounds().max[i]);
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([&](const ob::State* st) { return s.world->isValid(fromOmpl(st)); });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(SE3Space::kDefaultSegmentFraction);
  ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
  toOmpl(s.start, start);
  toOmpl(s.goal, goal);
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
