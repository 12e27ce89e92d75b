#pragma once
// A motion-planning problem: the space, the collision world, start and goal;
// for a rigid body in SE(3), and for a robot of joints (RobotScenario).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rsec/core/world/collision_world.h"
#include "rsec/core/space/joint_space.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/robot/robot_collision_world.h"
#include "rsec/core/space/se3_space.h"

namespace rsec {

// Both kinds name their space, world and roadmap the same way, so PRM*,
// RSEC, SPANNER and the evaluation are templates over them (BasicRsec<Sc>, ...).
struct Scenario {
  using Space = SE3Space;
  using World = CollisionWorld;
  using State = rsec::State;
  using Roadmap = BasicRoadmap<SE3Metric>;

  std::string name;
  std::string source;        // the .cfg it was read from
  std::uint64_t hash = 0;    // of the .cfg and its meshes: tells roadmaps of different scenarios apart
  SE3Space space;
  std::unique_ptr<const CollisionWorld> world;
  State start;
  State goal;
  std::vector<std::string> files{};  // every file it was read from, the .cfg first: no output may replace one

  double diagonal() const { return space.diagonal(); }
};

struct RobotScenario {
  using Space = JointSpace;
  using World = RobotCollisionWorld;
  using State = JointState;
  using Roadmap = BasicRoadmap<JointSpace>;

  std::string name;
  std::string source;
  std::uint64_t hash = 0;  // of the .cfg, the URDF, the SRDF, the world and every link mesh
  JointSpace space;        // the robot's joint limits
  std::unique_ptr<const RobotCollisionWorld> world;
  JointState start;
  JointState goal;
  std::vector<std::string> files{};  // as Scenario's: the .cfg, URDF, SRDF, world, scene, request and link meshes
  std::string group{};               // the SRDF planning group its states move (empty: every moving joint)
  std::size_t allowed_entries = 0;   // a planning scene's allowed-collision entries that applied
  // False for a robot without a query of its own (no start, goal or
  // request: a roadmap for the robot rather than a problem); start and goal
  // then stand at the middle of the joints' limits, unchecked.
  bool has_query = true;

  double diagonal() const { return space.diagonal(); }
};

}  // namespace rsec
