// The Panda arm of data/robots from its URDF and SRDF: its kinematics, its
// self-collision, the displacement bound on its meshes, and the errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <numbers>

#include "rsec/core/robot/robot_collision_world.h"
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
  const std::string mimic = write("mi.urdf", R"(<robot name="r"><link name="a"/><link name="b"/>
      <joint name="j" type="fixed"><parent link="a"/><child link="b"/><mimic joint="nothing"/></joint></robot>)");
  expectError([&] { loadUrdf(mimic); }, {"mi.urdf", "joint j: mimics 'nothing', which is not a moving joint"});
  const std::string sphere = write("sp.urdf", R"(<robot name="r"><link name="a"><collision><geometry>
      <sphere radius="-1"/></geometry></collision></link></robot>)");
  expectError([&] { loadUrdf(sphere); }, {"sp.urdf", "link a collision", "positive finite dimensions"});
  const std::string package = write("p.urdf", R"(<robot name="r"><link name="base"><collision><geometry>
      <mesh filename="package://no_such_pkg/meshes/a.stl"/></geometry></collision></link></robot>)");
  expectError([&] { loadUrdf(package); }, {"p.urdf", "link base collision", "no_such_pkg"});
  expectError([&] { loadUrdf(write("x.urdf", "<robot")); }, {"x.urdf", "not a valid URDF"});
  expectError([&] { loadUrdf(dir.file("absent.urdf")); }, {"absent.urdf"});
  const RobotModel robot = loadUrdf(kPanda + "panda.urdf");
  expectError([&] { loadDisabledPairs(write("n.srdf", "<robot><disable_collisions link1=\"panda_link0\"/></robot>"), robot); },
              {"n.srdf", "disable_collisions line 1", "no link2"});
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

// Packages elsewhere: on the package path, else on ROS_PACKAGE_PATH.
TEST_F(UrdfErrors, PackageUrisAreFoundOnThePackagePath) {
  std::filesystem::create_directories(dir.file("share/other/pkgx/meshes"));
  std::filesystem::create_directories(dir.file("robots"));
  std::filesystem::copy_file(kPanda + "meshes/link1.stl", dir.file("share/other/pkgx/meshes/l.stl"));
  const std::string urdf = dir.file("robots/r.urdf");
  std::ofstream(urdf) << R"(<robot name="r"><link name="base"><collision><geometry>
      <mesh filename="package://pkgx/meshes/l.stl"/></geometry></collision></link></robot>)";
  unsetenv("ROS_PACKAGE_PATH");
  EXPECT_THROW(loadUrdf(urdf), InputError);  // not beside or above the URDF
  setPackagePath(dir.file("nowhere") + ":" + dir.file("share/other"));
  const RobotModel panda = loadUrdf(kPanda + "panda.urdf");
  EXPECT_EQ(loadUrdf(urdf).links()[0].collision.triangles.size(),
            panda.links()[panda.linkIndex("panda_link1")].collision.triangles.size());
  setPackagePath("");
  setenv("ROS_PACKAGE_PATH", dir.file("share/other/pkgx").c_str(), 1);  // a root that is the package itself
  EXPECT_NO_THROW(loadUrdf(urdf));
  unsetenv("ROS_PACKAGE_PATH");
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

// A robot as they come: a package:// URDF of many meshes, a planar base, a
// floating camera, mimic fingers, spheres, boxes and cylinders, and an SRDF
// naming a link it lacks, read through a .cfg (a path into the list of files
// read, which grows with every mesh, once crashed this).
class RobotAsItComes : public UrdfErrors {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir.file("ws/bot/meshes"));
    std::filesystem::create_directories(dir.file("ws/bot/urdf"));
    for (int i = 0; i < 7; ++i)
      std::filesystem::copy_file(kPanda + "meshes/link" + std::to_string(i) + ".stl",
                                 dir.file("ws/bot/meshes/m" + std::to_string(i) + ".stl"));
    std::string meshes;
    for (int i = 1; i < 7; ++i)
      meshes += "<collision><origin xyz=\"0 0 " + std::to_string(0.1 * i) +
                "\"/><geometry><mesh filename=\"package://bot/meshes/m" + std::to_string(i) +
                ".stl\" scale=\"0.2 0.2 0.2\"/></geometry></collision>";
    write("ws/bot/urdf/bot.urdf", R"(<robot name="bot">
  <link name="odom"/>
  <link name="base"><collision><geometry><mesh filename="package://bot/meshes/m0.stl"/></geometry></collision></link>
  <link name="arm">)" + meshes + R"(</link>
  <link name="hand"><collision><geometry><box size="0.1 0.2 0.05"/></geometry></collision>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.02" length="0.1"/></geometry></collision></link>
  <link name="left"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <link name="right"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <link name="camera"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="base_joint" type="planar"><parent link="odom"/><child link="base"/></joint>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.4"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="continuous"><parent link="arm"/><child link="hand"/><origin xyz="0.5 0 1.4"/>
    <axis xyz="1 0 0"/></joint>
  <joint name="left_finger" type="prismatic"><parent link="hand"/><child link="left"/><origin xyz="0 0.05 0.1"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
  <joint name="right_finger" type="prismatic"><parent link="hand"/><child link="right"/><origin xyz="0 -0.05 0.1"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/><mimic joint="left_finger" multiplier="2" offset="0.001"/></joint>
  <joint name="camera_joint" type="floating"><parent link="base"/><child link="camera"/><origin xyz="0 0 2"/></joint>
</robot>)");
    write("ws/bot/bot.srdf", R"(<robot name="bot"><disable_collisions link1="base" link2="arm" reason="Adjacent"/>
  <disable_collisions link1="hand" link2="bellows_link2" reason="Never"/>
  <disable_collisions link1="left" link2="right" reason="Never"/></robot>)");
    write("ws/world.obj", "v 5 5 5\nv 6 5 5\nv 5 6 5\nf 1 2 3\n");
  }
  std::string cfg(const std::string& keys) {
    return write("ws/bot.cfg", "[problem]\nurdf=bot/urdf/bot.urdf\n" + keys + "start=0 0 0.02\ngoal=1 3 0\n");
  }
};

TEST_F(RobotAsItComes, LoadsWithAndWithoutItsSrdfAndWorld) {
  const RobotModel panda = loadUrdf(kPanda + "panda.urdf");
  for (const std::string keys : {"srdf=bot/bot.srdf\nworld=world.obj\n", "world=world.obj\n", "srdf=bot/bot.srdf\n", ""}) {
    const RobotScenario s = loadRobotScenario(cfg(keys));
    const RobotModel& robot = s.world->robot();
    ASSERT_EQ(robot.activeJoints().size(), 3u) << keys;  // no planar, floating or mimic joint among them
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(robot.joints()[robot.activeJoints()[i]].name, std::vector<std::string>({"shoulder", "wrist", "left_finger"})[i]);
    EXPECT_TRUE(s.space.joints()[1].continuous);
    std::size_t six_meshes = 0;
    for (int i = 1; i < 7; ++i) six_meshes += panda.links()[panda.linkIndex("panda_link" + std::to_string(i))].collision.triangles.size();
    EXPECT_EQ(robot.links()[robot.linkIndex("arm")].collision.triangles.size(), six_meshes);
    EXPECT_EQ(robot.links()[robot.linkIndex("hand")].shapes.size(), 2u);
    EXPECT_TRUE(s.world->isValid(s.start)) << keys << s.world->whyInvalid(s.start);
  }
}

TEST_F(RobotAsItComes, MimicFingersFollowTheirLeaderAndTheBoundCoversThem) {
  const RobotModel robot = loadUrdf(dir.file("ws/bot/urdf/bot.urdf"));
  const JointState q = (JointState(3) << 0.3, 0.5, 0.02).finished();
  const auto poses = robot.linkPoses(q);
  const int hand = robot.linkIndex("hand"), right = robot.linkIndex("right");
  // right = hand * origin * translation(2 * 0.02 + 0.001 along -y)
  const Eigen::Vector3d in_hand = poses[hand].inverse() * poses[right].translation();
  EXPECT_TRUE(in_hand.isApprox(Eigen::Vector3d(0, -0.05 - 0.041, 0.1), 1e-12)) << in_hand.transpose();
  EXPECT_TRUE(poses[robot.linkIndex("camera")].translation().isApprox(Eigen::Vector3d(0, 0, 2), 1e-12));
  // Moving the leader alone moves the right finger twice as far as the left.
  const JointSpace space(robot.jointLimits());
  const JointState open = (JointState(3) << 0.3, 0.5, 0.04).finished();
  const double moved = (robot.linkPoses(open)[right].translation() - poses[right].translation()).norm();
  EXPECT_NEAR(moved, 0.04, 1e-12);
  EXPECT_GE(robot.displacementBound(space, q, open), moved);
}

TEST_F(RobotAsItComes, AnSrdfPairOfAMissingLinkIsSkipped) {
  const RobotModel robot = loadUrdf(dir.file("ws/bot/urdf/bot.urdf"));
  const auto pairs = loadDisabledPairs(dir.file("ws/bot/bot.srdf"), robot);
  EXPECT_EQ(pairs.size(), 2u);  // the pair with bellows_link2 is left out, with a warning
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
              {"r.cfg: goal: goal is invalid: panda_joint4 = 0 beyond [-3.0718, -0.0698]"});
  const std::string folded = "0 0 0 -0.1 0 0 0.785";  // the hand folded back onto link5
  expectError([&] { loadRobotScenario(cfg("urdf=" + urdf + "\nstart=" + folded + "\ngoal=" + ready + "\n")); },
              {"r.cfg: start: start is invalid: panda_link5 - panda_link7"});
  expectError([&] { loadRobotScenario(cfg("urdf=" + urdf + "\nsrfd=x.srdf\nstart=" + ready + "\ngoal=" + ready + "\n")); },
              {"r.cfg: srfd: unknown key in [problem] (allowed: name, urdf, srdf, world, scene, request, group, start, goal)"});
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
