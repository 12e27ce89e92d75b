#pragma once
// Robots from URDF (Debian's urdfdom) with their collision meshes loaded
// through assimp, and the link pairs an SRDF disables.
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/robot_model.h"

namespace rsec {

// Each link's collision elements (meshes, with their scale, and boxes and
// cylinders, the cylinder as a prism around it) merged into one mesh in the
// link frame. Mesh files are found relative to the URDF, or for
// package://NAME/... in a directory NAME beside the URDF or above it.
// Throws InputError naming the file and the link or joint: unreadable XML, a
// floating, planar or mimic joint, a sphere, a missing or empty mesh. The
// mesh files read are appended to `mesh_files` when it is given.
RobotModel loadUrdf(const std::string& path, std::vector<std::string>* mesh_files = nullptr);

// The disable_collisions pairs of an SRDF file as link indices of `robot`.
// Throws InputError for unreadable XML or a link the robot does not have.
std::vector<std::pair<int, int>> loadDisabledPairs(const std::string& srdf_path, const RobotModel& robot);

}  // namespace rsec
