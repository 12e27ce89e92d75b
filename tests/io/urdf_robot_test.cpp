// The Panda arm of data/robots from its URDF and SRDF: its kinematics, its
// self-collision, the displacement bound on its meshes, and the errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <numbers>

#include "rsec/core/robot_collision_world.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"
#include "rsec/io/urdf_robot.h"
#include "files.h"

namespace rsec {
namespace {

const std::string kPanda = std::string(RSEC_DATA_DIR) + "/robots/panda/";

JointState panda(std::initializer_list<double> q) {
  JointState s(static_cast<Eigen::Index>(q.size()));
  std::copy(q.begin(), q.end(), s.data());
  return s;
}
const JointState kReady = panda({0, -0.785, 0, -2.356, 0, 1.571, 0.785});

TEST(UrdfRobot, LoadsThePandasJointsLimitsAndMeshes) {
  const RobotModel robot = loadUrdf(kPanda + "panda.urdf");
  EXPECT_EQ(robot.name(), "panda");
  ASSERT_EQ(robot.activeJoints().size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(robot.joints()[robot.activeJoints()[i]].name, "panda_joint" + std::to_string(i + 1));
  const auto limits = robot.jointLimits();
  EXPECT_DOUBLE_EQ(limits[3].lower, -3.0718);
  EXPECT_DOUBLE_EQ(limits[5].upper, 3.7525);
  EXPECT_EQ(robot.links().size(), 10u);
  for (const char* link : {"panda_link0", "panda_link7", "panda_hand"})
    EXPECT_GT(robot.links()[robot.linkIndex(link)].collision.triangles.size(), 100u) << link;
  EXPECT_TRUE(robot.links()[robot.linkIndex("panda_link8")].collision.triangles.empty());
}

TEST(UrdfRobot, TheFlangeSitsWhereFrankasKinematicsPutIt) {
  const RobotModel robot = loadUrdf(kPanda + "panda.urdf");
  // At q = 0 the flange is a7 = 0.088 out and d1 + d3 + d5 - d_flange = 0.926 up.
  const auto poses = robot.linkPoses(JointState::Zero(7));
  EXPECT_TRUE(poses[robot.linkIndex("panda_link8")].translation().isApprox(Eigen::Vector3d(0.088, 0, 0.926), 1e-9));
  // Turning joint 1 by 90 degrees swings it onto y.
  const auto turned = robot.linkPoses(panda({std::numbers::pi / 2, 0, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(turned[robot.linkIndex("panda_link8")].translation().isApprox(Eigen::Vector3d(0, 0.088, 0.926), 1e-9));
}

TEST(UrdfRobot, SelfCollisionSkipsTheSrdfsPairs) {
  RobotModel robot = loadUrdf(kPanda + "panda.urdf");
  const auto disabled = loadDisabledPairs(kPanda + "panda.srdf", robot);
  EXPECT_EQ(disabled.size(), 23u);
  const RobotCollisionWorld world(robot, TriangleMesh{}, disabled);
  const RobotCollisionWorld adjacent_only(robot, TriangleMesh{}, {});
  EXPECT_LT(world.selfPairs().size(), adjacent_only.selfPairs().size());
  EXPECT_TRUE(world.isValid(kReady));
  EXPECT_TRUE(world.isValid(panda({0, 0, 0, -0.1, 0, 1.5, 0.785})));  // upright
  EXPECT_FALSE(world.isValid(panda({0, 0, 0, -0.1, 0, 0, 0.785})));  // the hand folded back onto link5
  // The hand folded down onto the base.
  EXPECT_FALSE(world.isValid(panda({0, 1.7, 0, -3.0, 0, 3.7, 0})));
  int colliding = 0;
  Rng rng(2);
  for (int n = 0; n < 400; ++n) colliding += !world.isValid(world.limits().sampleUniform(rng));
  EXPECT_GT(colliding, 4);    // the arm can hit itself
  EXPECT_LT(colliding, 300);  // but mostly does not
}

TEST(UrdfRobot, NoMeshPointMovesFartherThanTheDisplacementBound) {
  const RobotModel robot = loadUrdf(kPanda + "panda.urdf");
  const JointSpace space(robot.jointLimits());
  Rng rng(8);
  for (int n = 0; n < 100; ++n) {
    const JointState a = space.sampleUniform(rng), b = space.interpolate(a, space.sampleUniform(rng), 0.1);
    const auto from = robot.linkPoses(a);
    double farthest = 0;
    for (int s = 1; s <= 8; ++s) {
      const auto at = robot.linkPoses(space.interpolate(a, b, s / 8.0));
      for (std::size_t l = 0; l < from.size(); ++l)
        for (const auto& v : robot.links()[l].collision.vertices) farthest = std::max(farthest, (at[l] * v - from[l] * v).norm());
    }
    const double bound = robot.displacementBound(space, a, b);
    EXPECT_LE(farthest, bound);
    EXPECT_GT(farthest, 0.1 * bound);  // and not uselessly loose
  }
}

class UrdfErrors : public ::testing::Test {
 protected:
  test::TempDir dir;
  std::string write(const std::string& name, const std::string& text) {
    dir.write(name, text);
    return dir.file(name);
  }
};

// The error f throws names every one of parts.
void expectError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  const std::string message = test::inputErrorOf(f);
  for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << message;
}

TEST_F(UrdfErrors, NameTheFileAndTheLinkOrJoint) {
  const std::string missing_mesh = write("m.urdf", R"(<robot name="r"><link name="base"><collision><geometry>
      <mesh filename="nowhere.stl"/></geometry></collision></link></robot>)");
  expectError([&] { loadUrdf(missing_mesh); }, {"nowhere.stl"});
  const std::string floating = write("f.urdf", R"(<robot name="r"><link name="a"/><link name="b"/>
      <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)");
  expectError([&] { loadUrdf(floating); }, {"f.urdf", "joint free", "floating"});
  const std::string package = write("p.urdf", R"(<robot name="r"><link name="base"><collision><geometry>
      <mesh filename="package://no_such_pkg/meshes/a.stl"/></geometry></collision></link></robot>)");
  expectError([&] { loadUrdf(package); }, {"p.urdf", "link base collision", "no_such_pkg"});
  expectError([&] { loadUrdf(write("x.urdf", "<robot")); }, {"x.urdf", "not a valid URDF"});
  expectError([&] { loadUrdf(dir.file("absent.urdf")); }, {"absent.urdf"});
  const RobotModel robot = loadUrdf(kPanda + "panda.urdf");
  const std::string srdf = write("s.srdf", "<robot name=\"panda\">\n<disable_collisions link1=\"panda_link0\" "
                                           "link2=\"panda_link1\"/>\n<disable_collisions link1=\"panda_link0\" "
                                           "link2=\"elbow\"/>\n</robot>");
  expectError([&] { loadDisabledPairs(srdf, robot); }, {"s.srdf", "disable_collisions line 3", "elbow"});
  expectError([&] { loadDisabledPairs(write("b.srdf", "<robot><disable"), robot); }, {"b.srdf", "not valid XML"});
}

TEST_F(UrdfErrors, EveryCutOfThePandasFilesIsReadOrRefusedByName) {
  const std::string urdf = test::readText(kPanda + "panda.urdf"), srdf = test::readText(kPanda + "panda.srdf");
  const RobotModel robot = loadUrdf(kPanda + "panda.urdf");
  std::filesystem::create_directories(dir.file("meshes"));
  for (const auto& e : std::filesystem::directory_iterator(kPanda + "meshes"))
    std::filesystem::copy_file(e.path(), dir.file("meshes/" + e.path().filename().string()));
  int refused = 0;
  for (std::size_t n = 0; n < urdf.size(); n += 61) {
    const std::string path = write("cut.urdf", urdf.substr(0, n));
    const std::string message = test::inputErrorOf([&] { loadUrdf(path); });
    if (message == "no error") continue;
    ++refused;
    EXPECT_NE(message.find("cut.urdf"), std::string::npos) << message;
  }
  EXPECT_GT(refused, 0);
  for (std::size_t n = 0; n < srdf.size(); n += 37) {
    const std::string path = write("cut.srdf", srdf.substr(0, n));
    const std::string message = test::inputErrorOf([&] { loadDisabledPairs(path, robot); });
    if (message != "no error") {
      EXPECT_NE(message.find("cut.srdf"), std::string::npos) << message;
    }
  }
}

TEST_F(UrdfErrors, PackageUrisAreFoundAboveTheUrdf) {
  std::filesystem::create_directories(dir.file("ws/my_robot/meshes"));
  std::filesystem::create_directories(dir.file("ws/my_robot/urdf"));
  std::filesystem::copy_file(kPanda + "meshes/link1.stl", dir.file("ws/my_robot/meshes/l.stl"));
  const std::string urdf = dir.file("ws/my_robot/urdf/r.urdf");
  std::ofstream(urdf) << R"(<robot name="r"><link name="base"><collision><origin xyz="0 0 1"/><geometry>
      <mesh filename="package://my_robot/meshes/l.stl" scale="2 2 2"/></geometry></collision></link></robot>)";
  const RobotModel robot = loadUrdf(urdf);
  const RobotModel panda_robot = loadUrdf(kPanda + "panda.urdf");
  const auto& original = panda_robot.links()[panda_robot.linkIndex("panda_link1")].collision.vertices;
  ASSERT_EQ(robot.links()[0].collision.vertices.size(), original.size());
  EXPECT_TRUE(robot.links()[0].collision.vertices[5].isApprox(2 * original[5] + Eigen::Vector3d(0, 0, 1)));
}

TEST(RobotScenario, ThePandaShelfIsABuiltIn) {
  ASSERT_TRUE(isRobotScenario("panda_shelf"));
  EXPECT_FALSE(isRobotScenario("easy"));
  const RobotScenario s = loadRobotScenario("panda_shelf");
  EXPECT_EQ(s.name, "panda_shelf");
  EXPECT_EQ(s.world->robot().name(), "panda");
  EXPECT_EQ(s.space.dimension(), 7);
  EXPECT_TRUE(s.start.isApprox(kReady));
  EXPECT_EQ(s.world->selfPairs().size(), 13u);  // 36 pairs of 9 links with geometry, less the SRDF's 23
  // The hand in the lowest compartment: the goal's hand is inside the shelf.
  const Eigen::Vector3d hand =
      s.world->robot().linkPoses(s.goal)[s.world->robot().linkIndex("panda_hand")].translation();
  EXPECT_GT(hand.x(), 0.5);
  EXPECT_LT(hand.z(), 0.3);
  EXPECT_NEAR(s.diagonal(), JointSpace(s.world->robot().jointLimits()).diagonal(), 0);
}

TEST_F(UrdfErrors, RobotScenarioErrorsNameTheCfgAndTheKey) {
  const std::string urdf = kPanda + "panda.urdf\nsrdf=" + kPanda + "panda.srdf",
                    ready = "0 -0.785 0 -2.356 0 1.571 0.785";
  const auto cfg = [&](const std::string& keys) { return write("r.cfg", "[problem]\n" + keys); };
  expectError([&] { loadRobotScenario(cfg("urdf=" + urdf + "\nstart=0 1 2\ngoal=" + ready + "\n")); },
              {"r.cfg: start: 3 values for the 7 joints panda_joint1 panda_joint2"});
  expectError([&] { loadRobotScenario(cfg("urdf=" + urdf + "\nstart=" + ready + "\ngoal=0 a 0 0 0 0 0\n")); },
              {"r.cfg: goal: not a number: 'a'"});
  expectError([&] { loadRobotScenario(cfg("urdf=" + urdf + "\nstart=" + ready + "\ngoal=0 0 0 0 0 0 0\n")); },
              {"r.cfg: goal: goal state is in collision or beyond a joint limit"});  // joint 4 at 0
  expectError([&] { loadRobotScenario(cfg("urdf=missing.urdf\nstart=0\ngoal=0\n")); }, {"r.cfg: urdf:", "missing.urdf"});
  expectError([&] { loadRobotScenario(cfg("urdf=" + kPanda + "panda.urdf\nsrdf=no.srdf\nstart=" + ready + "\ngoal=" + ready)); },
              {"r.cfg: srdf:", "no.srdf"});
  expectError([&] { loadRobotScenario(cfg("urdf=" + urdf + "\nworld=no.obj\nstart=" + ready + "\ngoal=" + ready)); },
              {"r.cfg: world:", "no.obj"});
  expectError([&] { parseScenarioFile(cfg("urdf=" + urdf + "\n")); }, {"r.cfg: urdf: a robot scenario"});
  // Without an SRDF only the links a joint joins are skipped.
  const RobotScenario bare =
      loadRobotScenario(cfg("urdf=" + kPanda + "panda.urdf\nstart=" + ready + "\ngoal=" + ready + "\n"));
  // 36 less the 7 joints between meshes and link7-hand, joined through link8, which has none.
  EXPECT_EQ(bare.world->selfPairs().size(), 28u);
  EXPECT_NE(bare.hash, loadRobotScenario("panda_shelf").hash);
}

}  // namespace
}  // namespace rsec
