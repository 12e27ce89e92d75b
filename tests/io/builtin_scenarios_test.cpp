// Data validation of the built-in scenarios: each loads with valid start and
// goal, and OMPL's own RRTConnect connects them well under a minute using our
// collision world as its validity checker; on their meshes rsec's collision
// and distance answers are FCL's own, and its world's grid answers as FCL.
#include <gtest/gtest.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <bit>
#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "fcl_traversals.h"
#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/world/collision_world.h"
#include "rsec/core/world/detail/distance_grid.h"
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
  std::vector<std::pair<fcl::Transform3d, fcl::Transform3d>> poses;
  for (int i = 0; i < 400; ++i)
    poses.emplace_back(test::randomPose(rng, f.volume.min, f.volume.max), fcl::Transform3d::Identity());
  const double diagonal = f.volume.diagonal();
  const int touching = test::expectFclsAnswers(robot, world, poses, {diagonal / 100, diagonal / 20});
  EXPECT_GT(touching, 0);
  EXPECT_LT(touching, 400);
}

// The world's grid before FCL answers only as FCL would: every validity is
// FCL's, and no clearance bound exceeds FCL's distance, at uniform states
// and at states a hair's breadth from contact (bisected between a valid and
// an invalid state, where the grid is least sure).
TEST_P(Builtin, TheWorldAnswersAsFclNearContactAndFar) {
  const ScenarioFile f = parseScenarioFile(resolveScenarioPath(GetParam()));
  const ScenarioMeshes meshes = loadScenarioMeshes(f);
  const CollisionWorld world(meshes.robot, meshes.world, f.volume);
  detail::BvhModel robot, environment;
  detail::buildBvh(robot, meshes.robot);
  detail::buildBvh(environment, meshes.world);
  const SE3Space space(f.volume);
  Rng rng(9);
  std::vector<State> states;
  for (int i = 0; i < 300; ++i) states.push_back(space.sampleUniform(rng));
  for (int i = 0; i + 1 < 300; ++i) {
    State free = states[i], hit = states[i + 1];
    if (world.isValid(free) == world.isValid(hit)) continue;
    if (!world.isValid(free)) std::swap(free, hit);
    for (int k = 0; k < 30; ++k) {
      const State mid = SE3Space::interpolate(free, hit, 0.5);
      (world.isValid(mid) ? free : hit) = mid;
    }
    states.push_back(free);
    states.push_back(hit);
  }
  const double diagonal = f.volume.diagonal();
  int near = 0;
  for (const State& s : states) {
    const fcl::Transform3d pose = test::poseOf(s);
    ASSERT_EQ(world.isValid(s),
              f.volume.contains(s.t) && !test::fclInContact(robot, pose, environment, fcl::Transform3d::Identity()));
    const double exact = test::fclNodeDistance(robot, pose, environment, fcl::Transform3d::Identity(), 0.0,
                                               std::numeric_limits<double>::infinity());
    near += exact > 0 && exact < diagonal / 1000;
    for (const double enough : {diagonal / 200, diagonal / 20, diagonal})
      EXPECT_LE(world.clearanceLowerBound(s, 0.5, enough), exact);
  }
  EXPECT_GT(near, 20);
}

// The distance grid of each built-in's environment, at the world's spacing
// and reach, holds the values recorded by its first fill (which measured
// every point against every triangle within reach): a faster fill must
// leave each bound as it was, to the bit. A hash of 20,000 lookups.
TEST_P(Builtin, TheDistanceGridHoldsTheRecordedBounds) {
  const ScenarioFile f = parseScenarioFile(resolveScenarioPath(GetParam()));
  const ScenarioMeshes meshes = loadScenarioMeshes(f);
  double radius = 0;
  for (const auto& v : meshes.robot.vertices) radius = std::max(radius, v.norm());
  Eigen::AlignedBox3d region(f.volume.min, f.volume.max);
  region.min().array() -= radius;
  region.max().array() += radius;
  const detail::DistanceGrid grid(meshes.world, region, 0.15 * radius, 3 * radius);
  std::mt19937_64 rng(1);
  std::uint64_t hash = 1469598103934665603u;
  for (int i = 0; i < 20000; ++i) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<double>(region.min()[k], region.max()[k])(rng);
    hash = (hash ^ std::bit_cast<std::uint64_t>(grid.lowerBound(p))) * 1099511628211u;
  }
  const std::map<std::string, std::uint64_t> recorded = {{"easy", 0x546a4782ce87ad99u},
                                                         {"cubicles", 0x21af49dfe576b31bu},
                                                         {"bugtrap", 0x842ca0466959daa8u},
                                                         {"alpha", 0x62d982403bbba982u}};
  EXPECT_EQ(hash, recorded.at(GetParam()));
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
