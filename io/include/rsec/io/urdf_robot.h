#pragma once
// Robots from URDF (Debian's urdfdom) with their collision meshes loaded
// through assimp, and the link pairs an SRDF disables.
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/robot/robot_model.h"

namespace rsec {

// Where package://NAME/... is looked for: ROOT/NAME for each root of a
// colon-separated list (a root named NAME is the package itself), in
// order. Unset (or set empty), ROS_PACKAGE_PATH's roots serve, else the
// URDF's folder and each folder above it. For the whole process
// (`rsec --package-path`).
void setPackagePath(const std::string& roots);

// Each link's collision meshes (with their scale) merged into one mesh in
// the link frame, and its boxes, cylinders and spheres as FCL's shapes.
// Mesh files are found relative to the URDF, file://PATH as PATH, and
// package://NAME/... on the package path (setPackagePath). Mimic joints follow their
// leaders; planar and floating joints are held at their zero pose (a
// warning says so). Throws InputError naming the file and the link or
// joint: unreadable XML, a primitive without positive dimensions, a missing
// or empty mesh, a mimic joint of no moving joint. The mesh files read are
// appended to `mesh_files` when it is given.
RobotModel loadUrdf(const std::string& path, std::vector<std::string>* mesh_files = nullptr);

// A planning group of an SRDF: its active joints (moving, not mimic) in the
// robot's coordinate order, from its chain, joint, link and group members
// (a link member stands for the joint that places it).
struct SrdfGroup {
  std::string name;
  std::vector<std::string> joints;
  bool chain = false;  // it has a chain member
};

// Every group of an SRDF, in file order. Throws InputError naming the file
// and the group for a member the robot lacks or a subgroup that is not
// defined, or a cycle of subgroups.
std::vector<SrdfGroup> loadSrdfGroups(const std::string& srdf_path, const RobotModel& robot);

// The name of the SRDF's virtual joint that places `root_link` (MoveIt's
// joint between the planning frame and the robot), or "" when it has none.
std::string loadSrdfVirtualJoint(const std::string& srdf_path, const std::string& root_link);

// The disable_collisions pairs of an SRDF file as link indices of `robot`;
// a pair naming a link the robot lacks is skipped with a warning. Throws InputError for unreadable XML or a pair without both links.
std::vector<std::pair<int, int>> loadDisabledPairs(const std::string& srdf_path, const RobotModel& robot);

}  // namespace rsec
