#pragma once
// MoveIt's messages as YAML files hold them (moveit_msgs/PlanningScene and
// moveit_msgs/MotionPlanRequest; MotionBenchMaker's sceneNNNN.yaml and
// requestNNNN.yaml): a scene's world objects, robot state and allowed
// collision matrix, and a request's group, start and joint goal. Vectors
// and quaternions are read as [x, y, z(, w)] or as {x: .., y: .., ...};
// a primitive's type as its name or shape_msgs' number.
//
// The files are input from elsewhere: a reader throws InputError naming
// the file and the field for anything it cannot take (a NaN or a
// quaternion that is not of unit length, a missing or non-positive
// dimension, an unknown primitive type, a truncated file, more than
// kMaxYamlNodes nodes visited, YAML aliases included), and reads nothing
// beyond the fields it knows.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/robot/robot_collision_world.h"

namespace rsec {

inline constexpr std::size_t kMaxYamlNodes = 5'000'000;  // nodes a reader visits, aliases counted again
inline constexpr std::size_t kMaxYamlBytes = 256u << 20;

struct PlanningSceneFile {
  std::string name;
  // world.collision_objects, posed in the planning frame: a box's dimensions
  // are its sides, a sphere's [radius], a cylinder's and a cone's [height,
  // radius] (shape_msgs/SolidPrimitive); meshes are their triangles.
  std::vector<WorldObject> objects;
  std::map<std::string, double> joint_positions;  // robot_state.joint_state
  // robot_state.multi_dof_joint_state: each multi-DOF joint's transform (the
  // SRDF's virtual joint places the robot's root link in the planning frame).
  std::map<std::string, Eigen::Isometry3d> joint_transforms;
  // allowed_collision_matrix: the pairs of names whose entry is true, and the
  // names whose default entry is.
  std::vector<std::pair<std::string, std::string>> allowed;
  std::vector<std::string> allowed_always;
};

PlanningSceneFile loadPlanningScene(const std::string& path);

// One joint of a goal: position, and how far above and below it may lie.
struct JointGoal {
  std::string joint;
  double position = 0, tolerance_above = 0, tolerance_below = 0;
};

struct MotionPlanRequestFile {
  std::string group;                      // group_name (empty: not given)
  std::map<std::string, double> start;    // start_state.joint_state
  std::vector<JointGoal> goal;            // goal_constraints[0].joint_constraints
  std::optional<double> allowed_planning_time;
};

MotionPlanRequestFile loadMotionPlanRequest(const std::string& path);

}  // namespace rsec
