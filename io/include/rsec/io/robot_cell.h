#pragma once
// What a MoveIt work cell adds to a robot (io/moveit_yaml.h for the files):
// the planning group its states move, the pairs a planning scene's allowed
// collision matrix leaves unchecked, and a request's start and joint goal
// in the group's coordinates.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/robot/robot_collision_world.h"
#include "rsec/io/moveit_yaml.h"
#include "rsec/io/urdf_robot.h"

namespace rsec {

// The group named `asked`; when none is asked, the SRDF's only group with a
// chain, or none (every moving joint) when it has no such group. Throws
// InputError naming `file` and `field` for a group the SRDF lacks, or when
// it has several chain groups (naming them).
const SrdfGroup* chooseGroup(const std::vector<SrdfGroup>& groups, const std::string& asked, const std::string& file,
                             const std::string& field);

// The SRDF's disabled link pairs with the scene's allowed entries: a pair of
// links, a link and an object, or a name whose default entry allows
// everything. Entries naming neither a link nor an object are counted in
// `unknown` and otherwise ignored, as MoveIt does.
struct AllowedFromScene {
  AllowedContacts allowed;
  std::size_t used = 0, unknown = 0;  // the scene's entries that applied, and those that named nothing
};
AllowedFromScene allowedContacts(const RobotModel& robot, const std::vector<WorldObject>& objects,
                                 std::vector<std::pair<int, int>> disabled, const PlanningSceneFile* scene);

// A state of the robot's active joints from values by name (other names are
// ignored: joints outside the group); InputError naming `file` and `field`
// and the joint when one is missing.
JointState jointStateOf(const RobotModel& robot, const std::map<std::string, double>& values, const std::string& file,
                        const std::string& field);

// A joint goal as a state: each active joint's position, brought within its
// limits when its tolerance allows (MoveIt's goal region). InputError
// naming the joint the goal leaves unset.
JointState goalStateOf(const RobotModel& robot, const std::vector<JointGoal>& goal, const std::string& file);

}  // namespace rsec
