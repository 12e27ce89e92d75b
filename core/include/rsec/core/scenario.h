#pragma once
// A motion-planning problem: the space, the collision world, start and goal;
// for a rigid body in SE(3), and for a robot of joints (RobotScenario).
#include <cstdint>
#include <memory>
#include <string>

#include "rsec/core/collision_world.h"
#include "rsec/core/joint_space.h"
#include "rsec/core/robot_collision_world.h"
#include "rsec/core/se3_space.h"

namespace rsec {

struct Scenario {
  std::string name;
  std::string source;        // the .cfg it was read from
  std::uint64_t hash = 0;    // of the .cfg and its meshes: tells roadmaps of different scenarios apart
  SE3Space space;
  std::unique_ptr<const CollisionWorld> world;
  State start;
  State goal;

  // The drift bound and the query rules are relative to this.
  double workspaceDiagonal() const { return space.bounds().diagonal(); }
};

struct RobotScenario {
  std::string name;
  std::string source;
  std::uint64_t hash = 0;  // of the .cfg, the URDF, the SRDF, the world and every link mesh
  std::unique_ptr<const RobotCollisionWorld> world;
  JointState start;
  JointState goal;

  const JointSpace& space() const { return world->limits(); }
  // The drift bound is relative to the joint space's diagonal, as the
  // paper's is to the workspace's.
  double diagonal() const { return space().maximumExtent(); }
};

}  // namespace rsec
