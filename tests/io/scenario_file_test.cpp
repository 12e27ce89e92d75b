// OMPL.app-style .cfg files: the good case and every kind of bad input.
#include <gtest/gtest.h>

#include "files.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"
#include "worlds.h"

namespace rsec {
namespace {

const char* kCube =
    "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
    "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";

class CfgFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir.write("robot.obj", kCube);
    dir.write("world.obj", kCube);
  }
  // A good file with `change` applied: "key=value" replaces, "-key" removes, "+key=value" adds.
  std::string cfg(const std::string& change = "") {
    std::vector<std::pair<std::string, std::string>> keys{
        {"name", "tiny"},       {"robot", "robot.obj"},   {"world", "world.obj"},  {"start.x", "5"},
        {"start.y", "0"},       {"start.z", "0"},         {"start.theta", "0"},    {"start.axis.x", "0"},
        {"start.axis.y", "0"},  {"start.axis.z", "1"},    {"goal.x", "-5"},        {"goal.y", "0"},
        {"goal.z", "0"},        {"goal.theta", "1.5708"}, {"goal.axis.x", "0"},    {"goal.axis.y", "0"},
        {"goal.axis.z", "1"},   {"volume.min.x", "-10"},  {"volume.min.y", "-10"}, {"volume.min.z", "-10"},
        {"volume.max.x", "10"}, {"volume.max.y", "10"},   {"volume.max.z", "10"}};
    std::string text = "# a comment\n[solver]\nplanner=kpiece\n[problem]\n";
    const auto eq = change.find('=');
    for (const auto& [k, v] : keys) {
      if (change == "-" + k) continue;
      text += k + "=" + (eq != std::string::npos && change.substr(0, eq) == k ? change.substr(eq + 1) : v) + "\n";
    }
    if (change.starts_with("+")) text += change.substr(1) + "\n";
    text += "[other]\nanything=goes\n";
    dir.write("s.cfg", text);
    return dir.file("s.cfg");
  }
  static std::string errorOf(const std::string& path) {
    return test::inputErrorOf([&] { loadScenario(path); });
  }
  test::TempDir dir;
};

TEST_F(CfgFiles, LoadsAGoodFileWithOmplAppSemantics) {
  const Scenario s = loadScenario(cfg());
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.start.t, Eigen::Vector3d(5, 0, 0));
  EXPECT_NEAR(SE3Space::rotationDistance(s.goal.q, Eigen::Quaterniond::Identity()), 1.5708 / 2, 1e-9);
  EXPECT_DOUBLE_EQ(s.diagonal(), std::sqrt(1200.0));
  EXPECT_EQ(s.world->robotTriangles(), 12u);
  EXPECT_FALSE(s.world->isValid(State{}));  // the robot cube overlaps the world cube at the origin
}

TEST_F(CfgFiles, EachBadInputNamesTheFileAndTheField) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"-robot", "robot: required key missing"},
      {"-goal.y", "goal.y: required key missing"},
      {"start.x=five", "start.x: not a number: 'five'"},
      {"volume.max.y=-20", "volume.max.y: empty or inverted volume"},
      {"volume.max.z=-10", "volume.max.z: empty or inverted volume"},
      {"start.x=0", "start: start is invalid: robot - world"},
      {"goal.x=20", "goal: goal is invalid: out of bounds"},
      {"+start.axis.w=1", "start.axis.w: unknown key in [problem] (allowed: name, robot, world"},
      {"world=nowhere.obj", "nowhere.obj: mesh file not found"},
      {"goal.axis.z=0", "goal.axis: zero rotation axis"},
  };
  for (const auto& [change, expected] : cases) {
    const std::string message = errorOf(cfg(change));
    EXPECT_NE(message.find(expected), std::string::npos) << change << " gave: " << message;
    EXPECT_NE(message.find(".cfg") == std::string::npos ? message.find(".obj") : 0, std::string::npos) << message;
  }
}

// The keys OMPL.app's own scenarios set for its planners are read as theirs, not refused.
TEST_F(CfgFiles, OmplAppsPlannerKeysAreAccepted) {
  for (const char* key : {"+sampler=obstacle_based", "+objective=length", "+objective.threshold=10", "+control=kinematic"})
    EXPECT_EQ(errorOf(cfg(key)), "no error") << key;
}

TEST_F(CfgFiles, AMeshWithoutTrianglesOrGarbageIsRefused) {
  dir.write("flat.obj", "v 0 0 0\nv 1 0 0\n");
  EXPECT_NE(errorOf(cfg("robot=flat.obj")).find("flat.obj"), std::string::npos);
  dir.write("junk.obj", "this is not a mesh at all \x01\x02");
  EXPECT_NE(errorOf(cfg("world=junk.obj")).find("junk.obj"), std::string::npos);
}

TEST_F(CfgFiles, MissingFileAndMissingSection) {
  EXPECT_NE(errorOf(dir.file("absent.cfg")).find("file not found"), std::string::npos);
  EXPECT_NE(errorOf(dir.file("")).find("not a regular file"), std::string::npos);  // a directory
  dir.write("empty.cfg", "[solver]\nplanner=x\n");
  EXPECT_NE(errorOf(dir.file("empty.cfg")).find("[problem]: section missing"), std::string::npos);
  dir.write("broken.cfg", "[problem\nrobot=x\n");
  EXPECT_NE(errorOf(dir.file("broken.cfg")).find("line 1: malformed section header"), std::string::npos);
}

TEST_F(CfgFiles, AMeshErrorNamesTheCfgItsKeyAndTheMesh) {
  const std::string message = errorOf(cfg("world=nowhere.obj"));
  EXPECT_NE(message.find("s.cfg: world: "), std::string::npos) << message;
  EXPECT_NE(message.find("nowhere.obj: mesh file not found"), std::string::npos) << message;
}

TEST_F(CfgFiles, NonFiniteOrDegenerateMeshesAreRefused) {
  // A NaN vertex, or one that overflows a float, once left collision checking silently broken.
  for (const char* bad : {"v nan nan nan\n", "v 1e39 0 0\n"}) {
    dir.write("bad.obj", std::string(kCube) + bad + "f 1 2 9\n");
    const std::string message = errorOf(cfg("robot=bad.obj"));
    EXPECT_NE(message.find("s.cfg: robot: "), std::string::npos) << message;
    EXPECT_NE(message.find("not finite"), std::string::npos) << bad << " gave: " << message;
  }
  dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_NE(errorOf(cfg("world=line.obj")).find("degenerate"), std::string::npos) << errorOf(cfg("world=line.obj"));
}

TEST_F(CfgFiles, VolumesThatOverflowAreRefused) {
  std::string text = test::readText(cfg());
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"volume.min.x=-10\n", "volume.min.x=-1e308\n"},
                                    {"volume.max.x=10\n", "volume.max.x=1e308\n"}})
    text.replace(text.find(key), key.size(), value);
  dir.write("huge.cfg", text);
  EXPECT_NE(errorOf(dir.file("huge.cfg")).find("volume.min.x, volume.max.x: extent overflows"), std::string::npos)
      << errorOf(dir.file("huge.cfg"));
}

TEST_F(CfgFiles, ARepeatedKeyOrSectionIsRefused) {
  dir.write("twice.cfg", test::readText(cfg()) + "[problem]\nstart.x=1\n");
  EXPECT_NE(errorOf(dir.file("twice.cfg")).find("a second [problem] section"), std::string::npos);
  std::string text = test::readText(cfg());
  text.insert(text.find("start.y"), "start.x=7\n");
  dir.write("dup.cfg", text);
  EXPECT_NE(errorOf(dir.file("dup.cfg")).find("start.x: set twice (lines"), std::string::npos) << errorOf(dir.file("dup.cfg"));
}

}  // namespace
}  // namespace rsec
