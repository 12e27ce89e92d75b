#pragma once
// OMPL.app-style scenario files: an ini file whose [problem] section names
// the robot and world meshes (relative to the .cfg), the start and goal poses
// (position and axis-angle rotation, radians) and the translation bounds.
// Other sections are ignored; a key [problem] does not know is refused.
//
// A robot scenario's [problem] names a URDF instead (`urdf`, and optionally
// `srdf` for the link pairs never checked and `world` for a mesh; paths
// relative to the .cfg) and gives `start` and `goal` as joint values, one
// per moving joint that is not a mimic joint, in the order
// RobotModel::activeJoints lists them.
#include <string>

#include "rsec/core/world/mesh.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

struct ScenarioFile {
  std::string path;
  std::string name;
  std::string robot_mesh;  // resolved paths
  std::string world_mesh;
  State start;
  State goal;
  Bounds volume;
};

// Throws InputError naming the file and the key (also for a robot scenario).
ScenarioFile parseScenarioFile(const std::string& path);

// A built-in name (easy, cubicles, bugtrap, alpha) or a path to a .cfg.
std::string resolveScenarioPath(const std::string& name_or_path);

// The robot and world meshes of a scenario as the collision world holds them:
// the robot shifted so that its vertex mean is the origin a state places.
struct ScenarioMeshes {
  TriangleMesh robot, world;
};
ScenarioMeshes loadScenarioMeshes(const ScenarioFile& f);

enum class EndpointCheck { Require, Skip };
// Loads meshes and builds the collision world; with Require, a start or goal
// that is invalid is an InputError.
Scenario loadScenario(const std::string& name_or_path, EndpointCheck check = EndpointCheck::Require);
// The same from a parsed file and its loaded meshes (for a caller that needs the meshes too).
Scenario scenarioOf(const ScenarioFile& f, const ScenarioMeshes& meshes, EndpointCheck check = EndpointCheck::Require);

// An InputError naming the .cfg, the key (start or goal) and why the state
// is invalid (what collides with what, the joint beyond its limit).
// Sc: Scenario or RobotScenario.
template <class Sc>
void requireValidEndpoints(const Sc& s);

// Whether the .cfg names a URDF.
bool isRobotScenario(const std::string& name_or_path);
// The scenario's name, of either kind: the .cfg's `name`, or its file stem.
std::string scenarioName(const std::string& name_or_path);
// Loads the robot, its disabled pairs and the world; with Require, a start
// or goal in collision or beyond a limit is an InputError. Every error names
// the .cfg and its key. `world_mesh`, when given, receives the world's mesh
// (for a caller that draws it; empty without a world).
// A problem of a set (rsec bench): a scene and a request file that stand in
// for the .cfg's own (paths as given, not relative to the .cfg).
struct CellFiles {
  std::string scene, request;
};
RobotScenario loadRobotScenario(const std::string& name_or_path, EndpointCheck check = EndpointCheck::Require,
                                TriangleMesh* world_mesh = nullptr, const CellFiles& cell = {});

}  // namespace rsec
