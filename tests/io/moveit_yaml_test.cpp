// MoveIt's planning scenes and motion plan requests as YAML, and the work
// cell a .cfg makes of them with the Panda: every primitive kind, rotated
// poses, inline meshes, the allowed collision matrix, a request with extra
// joints out of order and a goal with tolerances, the SRDF group and the
// joints held outside it; and what an untrusted file is refused for.
#include "rsec/io/moveit_yaml.h"

#include <gtest/gtest.h>

#include <numbers>

#include "files.h"
#include "moveit_cell.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

using test::kRequest;
using test::kScene;
using test::kSrdf;

const std::string kPanda = std::string(RSEC_DATA_DIR) + "/robots/panda/";

class MoveItCell : public ::testing::Test {
 protected:
  void SetUp() override {
    dir.write("scene.yaml", kScene);
    dir.write("request.yaml", kRequest);
    dir.write("panda.srdf", kSrdf);
  }
  std::string cfg(const std::string& extra) const {
    dir.write("cell.cfg", "[problem]\nname=cell\nurdf=" + kPanda + "panda.urdf\nsrdf=panda.srdf\n" + extra);
    return dir.file("cell.cfg");
  }
  std::string refusal(const std::string& yaml, bool request = false) const {
    dir.write("bad.yaml", yaml);
    try {
      if (request) loadMotionPlanRequest(dir.file("bad.yaml"));
      else loadPlanningScene(dir.file("bad.yaml"));
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  }
  test::TempDir dir;
};

TEST_F(MoveItCell, ASceneHoldsEveryPrimitiveKindPosedInThePlanningFrame) {
  const PlanningSceneFile s = loadPlanningScene(dir.file("scene.yaml"));
  EXPECT_EQ(s.name, "cell");
  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_EQ(s.objects[0].name, "table");
  EXPECT_EQ(s.objects[0].shapes[0].kind, Shape::Kind::kBox);
  EXPECT_TRUE(s.objects[0].shapes[0].size.isApprox(Eigen::Vector3d(0.4, 0.4, 0.1)));
  EXPECT_EQ(s.objects[1].shapes[0].kind, Shape::Kind::kSphere);
  EXPECT_DOUBLE_EQ(s.objects[1].shapes[0].size.x(), 0.05);
  EXPECT_TRUE(s.objects[1].shapes[0].pose.translation().isApprox(Eigen::Vector3d(0.6, 0.4, 0.5)));
  // [height, radius] -> radius in x, length in y; the object pose turns its parts.
  const Shape& cylinder = s.objects[2].shapes[0];
  EXPECT_EQ(cylinder.kind, Shape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(cylinder.size.x(), 0.05);
  EXPECT_DOUBLE_EQ(cylinder.size.y(), 0.3);
  const Shape& cone = s.objects[2].shapes[1];
  EXPECT_EQ(cone.kind, Shape::Kind::kCone);
  EXPECT_TRUE(cone.pose.translation().isApprox(Eigen::Vector3d(0.6, -0.3, 0.2), 1e-6)) << cone.pose.translation();
  EXPECT_EQ(s.objects[3].mesh.triangles.size(), 1u);
  EXPECT_TRUE(s.objects[3].mesh.vertices[1].isApprox(Eigen::Vector3d(0.8, 0, 0.9)));
  EXPECT_EQ(s.joint_positions.at("panda_joint6"), 1.2);
  EXPECT_EQ(s.allowed, (std::vector<std::pair<std::string, std::string>>{{"panda_link0", "table"}}));
}

TEST_F(MoveItCell, ARequestsJointsAreReadByName) {
  const MotionPlanRequestFile r = loadMotionPlanRequest(dir.file("request.yaml"));
  EXPECT_EQ(r.group, "panda_arm");
  EXPECT_EQ(r.allowed_planning_time, 5.0);
  EXPECT_EQ(r.start.at("panda_joint4"), -2.356);
  EXPECT_EQ(r.start.at("panda_finger_joint1"), 0.03);
  ASSERT_EQ(r.goal.size(), 5u);
  EXPECT_EQ(r.goal[3].joint, "panda_joint4");
  EXPECT_EQ(r.goal[3].tolerance_below, 0.02);
}

TEST_F(MoveItCell, ACfgOfSceneRequestAndGroupIsTheGroupsScenario) {
  const RobotScenario s = loadRobotScenario(cfg("scene=scene.yaml\nrequest=request.yaml\n"), EndpointCheck::Skip);
  EXPECT_EQ(s.group, "panda_arm");
  ASSERT_EQ(s.space.dimension(), 5u);
  EXPECT_EQ(s.start[3], -2.356);  // panda_joint4, given fifth
  EXPECT_EQ(s.goal[3], -3.0718);  // brought within its limit by its tolerance
  EXPECT_EQ(s.goal[0], 1.0);
  // Joints 6 and 7 are held at the request's start (over the scene's state).
  dir.write("full.cfg", "[problem]\nurdf=" + kPanda + "panda.urdf\nstart=0 0 0 -2 0 1 0\ngoal=0 0 0 -2 0 1 0\n");
  const RobotScenario full = loadRobotScenario(dir.file("full.cfg"), EndpointCheck::Skip);
  JointState seven(7);
  seven << 0.3, -0.5, 0.1, -2, 0.2, 1.571, 0.785;
  const auto held = s.world->robot().linkPoses(seven.head(5));
  const auto all = full.world->robot().linkPoses(seven);
  for (std::size_t l = 0; l < all.size(); ++l) EXPECT_TRUE(held[l].isApprox(all[l], 1e-9)) << l;
  // The scene's objects by name; the table would touch the base but the ACM allows it.
  ASSERT_EQ(s.world->objects().size(), 4u);
  EXPECT_EQ(s.world->objects()[0].name, "table");
  EXPECT_EQ(s.allowed_entries, 1u);
  EXPECT_EQ(s.world->whyInvalid(s.start), "");
  for (const auto& file : {dir.file("scene.yaml"), dir.file("request.yaml")})
    EXPECT_NE(std::find(s.files.begin(), s.files.end(), file), s.files.end()) << file;
}

TEST_F(MoveItCell, WhatCollidesNamesTheObject) {
  std::string scene = kScene;
  scene.replace(scene.find("allowed_collision_matrix"), std::string::npos, "");
  dir.write("scene.yaml", scene);
  const RobotScenario s = loadRobotScenario(cfg("scene=scene.yaml\nrequest=request.yaml\n"), EndpointCheck::Skip);
  EXPECT_EQ(s.world->whyInvalid(s.start), "panda_link0 - table");
  EXPECT_THROW(loadRobotScenario(dir.file("cell.cfg")), InputError);
}

// A mobile robot's root where the scene's virtual joint puts it: with it,
// the table set down where the robot stands touches its base again.
TEST_F(MoveItCell, TheVirtualJointPlacesTheRobotInTheScene) {
  std::string srdf = kSrdf;
  srdf.replace(srdf.find("</robot>"), 8,
               R"(<virtual_joint name="world_joint" type="floating" parent_frame="world" child_link="panda_link0"/></robot>)");
  dir.write("panda.srdf", srdf);
  std::string scene = kScene;
  scene.replace(scene.find("allowed_collision_matrix"), std::string::npos, "");
  scene.replace(scene.find("- position: [0, 0, 0.05]"), 24, "- position: [3, 2, 0.05]");
  dir.write("scene.yaml", scene);
  const std::string cell = cfg("scene=scene.yaml\nrequest=request.yaml\n");
  const RobotScenario apart = loadRobotScenario(cell, EndpointCheck::Skip);
  EXPECT_EQ(apart.world->whyInvalid(apart.start), "");
  dir.write("scene.yaml", scene + "  multi_dof_joint_state:\n    joint_names: [world_joint]\n"
                                  "    transforms: [{translation: [3, 2, 0], rotation: [0, 0, 0.7071068, 0.7071068]}]\n");
  const RobotScenario placed = loadRobotScenario(cell, EndpointCheck::Skip);
  EXPECT_EQ(placed.world->whyInvalid(placed.start), "panda_link0 - table");
}

TEST_F(MoveItCell, TheGroupIsChosenAsMoveItWould) {
  EXPECT_EQ(loadRobotScenario(cfg("scene=scene.yaml\ngroup=wrist\nstart=0 0\ngoal=0 0\n"), EndpointCheck::Skip)
                .space.dimension(),
            2u);  // joint 6, and joint 7 for its link
  EXPECT_EQ(loadRobotScenario(cfg("group=both\nstart=0 0 0\ngoal=0 0 0\n"), EndpointCheck::Skip).space.dimension(), 3u);
  // One chain group: the default.
  EXPECT_EQ(loadRobotScenario(cfg("start=0 0 0 -2 0\ngoal=0 0 0 -2 0\n"), EndpointCheck::Skip).group, "panda_arm");
  try {
    loadRobotScenario(cfg("group=legs\nstart=0\ngoal=0\n"), EndpointCheck::Skip);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no group 'legs' in the SRDF (panda_arm, wrist, both)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadRobotScenario(cfg("request=request.yaml\nstart=0 0 0 0 0\n"), EndpointCheck::Skip), InputError);
}

TEST_F(MoveItCell, AnUntrustedSceneIsRefusedNamingTheField) {
  const auto says = [&](const std::string& yaml, const std::string& what, bool request = false) {
    const std::string r = refusal(yaml, request);
    EXPECT_NE(r.find(dir.file("bad.yaml")), std::string::npos) << r;
    EXPECT_NE(r.find(what), std::string::npos) << r;
  };
  const std::string object = "world:\n  collision_objects:\n    - id: o\n      primitives: [{type: box, dimensions: ";
  const std::string pose = "}]\n      primitive_poses: [{position: [0, 0, 0], orientation: ";
  says(object + "[1, 1, 1]" + pose + "[0, 0, 0, 2]}]\n", "orientation: not a unit quaternion");
  says(object + "[1, .nan, 1]" + pose + "[0, 0, 0, 1]}]\n", "not a finite number");
  says(object + "[1, -1, 1]" + pose + "[0, 0, 0, 1]}]\n", "dimensions: a dimension is not positive");
  says(object + "[1, 1]" + pose + "[0, 0, 0, 1]}]\n", "3 dimensions expected");
  says("world:\n  collision_objects:\n    - id: o\n      primitives: [{type: torus, dimensions: [1]}]\n"
       "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n",
       "unknown primitive 'torus'");
  says("world:\n  collision_objects:\n    - id: o\n      primitives: [{type: box, dimensions: [1, 1, 1]}]\n",
       "1 poses expected, one per part, not 0");
  says("world: {collision_objects: [{id: o, primitives: [{type: box", "not valid YAML");
  says(std::string(300, '[') + std::string(300, ']'), "nested deeper than");
  // An alias of a large object, repeated: small as text, counted as it is visited.
  std::string bomb = "big: &big {id: o, meshes: [{vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [";
  for (int i = 0; i < 2000; ++i) bomb += std::string(i ? ", " : "") + "[0, 1, 2]";
  bomb += "]}], mesh_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}\nworld: {collision_objects: [";
  for (int i = 0; i < 1000; ++i) bomb += std::string(i ? ", " : "") + "*big";
  says(bomb + "]}\n", "more than 5000000 YAML nodes");
  says("start_state: {joint_state: {name: [a, b], position: [1]}}\ngoal_constraints: [{joint_constraints: []}]\n",
       "2 names for 1 positions", true);
  says("start_state: {}\ngoal_constraints: [{joint_constraints: [{joint_name: a, position: 1, tolerance_above: -1}]}]\n",
       "tolerance_above: negative", true);
  says("start_state: {}\n", "goal_constraints: missing", true);
}

TEST_F(MoveItCell, ARequestWithoutAGroupJointIsRefusedNamingIt) {
  std::string request = kRequest;
  request.replace(request.find("      - {joint_name: panda_joint5"), std::string::npos, "");
  dir.write("request.yaml", request);
  try {
    loadRobotScenario(cfg("scene=scene.yaml\nrequest=request.yaml\n"), EndpointCheck::Skip);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no value for joint panda_joint5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rsec
