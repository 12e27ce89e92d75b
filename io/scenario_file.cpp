#include "rsec/io/scenario_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "rsec/io/errors.h"
#include "rsec/io/mesh_loader.h"
#include "rsec/io/moveit_yaml.h"
#include "rsec/io/robot_cell.h"
#include "rsec/io/read_file.h"
#include "rsec/io/urdf_robot.h"

namespace rsec {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The keys of [problem]; other sections are skipped. A repeated key or a
// second [problem] is refused: which one OMPL.app would use is not obvious.
std::map<std::string, std::string> problemSection(const std::string& path) {
  std::istringstream in(readFile(path));
  std::map<std::string, std::string> keys;
  std::map<std::string, int> key_line;
  std::string line, section;
  bool seen = false;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = "line " + std::to_string(number);
    line = trim(line);
    if (line.empty() || line[0] == '#' || line[0] == ';') continue;
    if (line.front() == '[') {
      if (line.back() != ']') throw InputError(path, where, "malformed section header");
      section = trim(line.substr(1, line.size() - 2));
      if (section == "problem" && seen) throw InputError(path, where, "a second [problem] section");
      seen = seen || section == "problem";
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw InputError(path, where, "expected key=value");
    if (section != "problem") continue;
    const std::string key = trim(line.substr(0, eq));
    if (const auto [it, fresh] = key_line.emplace(key, number); !fresh)
      throw InputError(path, key, "set twice (lines " + std::to_string(it->second) + " and " + std::to_string(number) + ")");
    keys[key] = trim(line.substr(eq + 1));
  }
  if (!seen) throw InputError(path, "[problem]", "section missing");
  return keys;
}

class Keys {
 public:
  Keys(std::string path, std::map<std::string, std::string> keys) : path_(std::move(path)), keys_(std::move(keys)) {}

  // A misspelt key would silently fall back to a default: refuse it, naming those allowed.
  void allowOnly(const std::vector<std::string>& allowed) const {
    for (const auto& [key, value] : keys_) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(path_, key, "unknown key in [problem] (allowed: " + list + ")");
    }
  }

  std::string text(const std::string& key) const {
    const auto it = keys_.find(key);
    if (it == keys_.end() || it->second.empty()) throw InputError(path_, key, "required key missing");
    return it->second;
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    return keys_.contains(key) ? text(key) : fallback;
  }
  bool has(const std::string& key) const { return keys_.contains(key); }
  double number(const std::string& key) const { return toNumber(key, text(key)); }
  // Numbers separated by spaces or commas.
  std::vector<double> numbers(const std::string& key) const {
    std::string list = text(key);
    std::replace(list.begin(), list.end(), ',', ' ');
    std::istringstream in(list);
    std::vector<double> out;
    for (std::string word; in >> word;) out.push_back(toNumber(key, word));
    return out;
  }
  double number(const std::string& key, double fallback) const {
    return keys_.contains(key) ? number(key) : fallback;
  }

  State pose(const std::string& prefix) const {
    State s;
    s.t = {number(prefix + ".x"), number(prefix + ".y"), number(prefix + ".z")};
    const double theta = number(prefix + ".theta", 0.0);
    const Eigen::Vector3d axis(number(prefix + ".axis.x", 0.0), number(prefix + ".axis.y", 0.0),
                               number(prefix + ".axis.z", 0.0));
    if (axis.norm() > 0) {
      s.q = Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis.normalized()));
    } else if (theta != 0.0) {
      throw InputError(path_, prefix + ".axis", "zero rotation axis with non-zero theta");
    }
    return s;
  }

 private:
  double toNumber(const std::string& key, const std::string& value) const {
    double out = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), out);
    if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(out))
      throw InputError(path_, key, "not a number: '" + value + "'");
    return out;
  }

  std::string path_;
  std::map<std::string, std::string> keys_;
};

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h) {
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

}  // namespace

namespace {

// A mesh's errors name the .cfg and its key as well as the mesh file.
// What `load` returns; its InputError, about a file the .cfg names, is
// re-thrown naming the .cfg and the key too.
template <typename Load>
auto naming(const std::string& path, const std::string& key, Load&& load) {
  try {
    return load();
  } catch (const InputError& e) {
    throw InputError(path, key, e.what());
  }
}

TriangleMesh meshOf(const ScenarioFile& f, const char* key, const std::string& mesh) {
  return naming(f.path, key, [&] { return loadMesh(mesh); });
}

}  // namespace

// The [problem] keys of a rigid body's .cfg: every one OMPL.app's own 25
// scenarios use (objective, control and sampler are read by its planners
// and ignored here).
std::vector<std::string> rigidKeys() {
  std::vector<std::string> keys{"name", "robot", "world", "objective", "objective.threshold", "control", "sampler"};
  for (const char* end : {"start", "goal"})
    for (const char* field : {"x", "y", "z", "theta", "axis.x", "axis.y", "axis.z"})
      keys.push_back(std::string(end) + "." + field);
  for (const char* bound : {"min", "max"})
    for (const char* axis : {"x", "y", "z"}) keys.push_back(std::string("volume.") + bound + "." + axis);
  return keys;
}

ScenarioFile parseScenarioFile(const std::string& path) {
  const Keys keys(path, problemSection(path));
  if (keys.has("urdf"))
    throw InputError(path, "urdf", "a robot scenario, where a rigid body's is read (loadRobotScenario reads "
                                   "it)");
  keys.allowOnly(rigidKeys());
  ScenarioFile f;
  f.path = path;
  f.name = keys.text("name", fs::path(path).stem().string());
  const fs::path dir = fs::path(path).parent_path();
  f.robot_mesh = (dir / keys.text("robot")).string();
  f.world_mesh = (dir / keys.text("world")).string();
  f.start = keys.pose("start");
  f.goal = keys.pose("goal");
  for (int i = 0; i < 3; ++i) {
    const std::string axis(1, "xyz"[i]);
    f.volume.min[i] = keys.number("volume.min." + axis);
    f.volume.max[i] = keys.number("volume.max." + axis);
    if (!(f.volume.max[i] > f.volume.min[i]))
      throw InputError(path, "volume.max." + axis, "empty or inverted volume (max must exceed min)");
    if (!std::isfinite(f.volume.max[i] - f.volume.min[i]))
      throw InputError(path, "volume.min." + axis + ", volume.max." + axis, "extent overflows (not finite)");
  }
  if (!std::isfinite(f.volume.diagonal())) throw InputError(path, "volume", "diagonal overflows (not finite)");
  return f;
}

std::string resolveScenarioPath(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".cfg")) return name_or_path;
  std::istringstream dirs(RSEC_DATA_DIRS);  // the source tree's data/, then the installed one
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path builtin = fs::path(dir) / "scenarios" / (name_or_path + ".cfg");
    if (fs::exists(builtin)) return builtin.string();
  }
  return name_or_path;
}

ScenarioMeshes loadScenarioMeshes(const ScenarioFile& f) {
  ScenarioMeshes m{meshOf(f, "robot", f.robot_mesh), meshOf(f, "world", f.world_mesh)};
  m.robot.translate(-m.robot.vertexMean());  // as OMPL.app: a state places the robot's vertex mean
  return m;
}

Scenario loadScenario(const std::string& name_or_path, EndpointCheck check) {
  const ScenarioFile f = parseScenarioFile(resolveScenarioPath(name_or_path));
  return scenarioOf(f, loadScenarioMeshes(f), check);
}

Scenario scenarioOf(const ScenarioFile& f, const ScenarioMeshes& meshes, EndpointCheck check) {
  Scenario s{f.name,
             f.path,
             fnv1a(readFile(f.world_mesh), fnv1a(readFile(f.robot_mesh), fnv1a(readFile(f.path), 0xcbf29ce484222325ULL))),
             SE3Space(f.volume),
             std::make_unique<CollisionWorld>(meshes.robot, meshes.world, f.volume),
             f.start,
             f.goal,
             {f.path, f.robot_mesh, f.world_mesh}};
  if (check == EndpointCheck::Require) requireValidEndpoints(s);
  return s;
}

namespace {

JointState jointsOf(const Keys& keys, const std::string& key, const RobotModel& robot, const std::string& path) {
  const std::vector<double> values = keys.numbers(key);
  if (values.size() != robot.activeJoints().size()) {
    std::string names;
    for (const int j : robot.activeJoints()) names += (names.empty() ? "" : " ") + robot.joints()[j].name;
    throw InputError(path, key, std::to_string(values.size()) + " values for the " +
                                    std::to_string(robot.activeJoints().size()) + " joints " + names);
  }
  return Eigen::Map<const JointState>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// Each moving joint at the middle of its limits (0 for a continuous one).
JointState middleOf(const RobotModel& robot) {
  const auto limits = robot.jointLimits();
  JointState q(static_cast<Eigen::Index>(limits.size()));
  for (std::size_t i = 0; i < limits.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = limits[i].continuous ? 0.0 : (limits[i].lower + limits[i].upper) / 2;
  return q;
}

}  // namespace

template <class Sc>
void requireValidEndpoints(const Sc& s) {
  for (const auto& [key, state] : {std::pair{"start", &s.start}, std::pair{"goal", &s.goal}})
    if (const std::string why = s.world->whyInvalid(*state); !why.empty())
      throw InputError(s.source, key, std::string(key) + " is invalid: " + why);
}

template void requireValidEndpoints(const Scenario&);
template void requireValidEndpoints(const RobotScenario&);

bool isRobotScenario(const std::string& name_or_path) {
  return problemSection(resolveScenarioPath(name_or_path)).contains("urdf");
}

std::string scenarioName(const std::string& name_or_path) {
  const std::string path = resolveScenarioPath(name_or_path);
  return Keys(path, problemSection(path)).text("name", fs::path(path).stem().string());
}

namespace {

// A .cfg's robot, SRDF and MoveIt cell files, read in turn; each path is
// copied before `read` grows (loadUrdf appends every mesh it reads).
struct RobotFiles {
  RobotModel robot;
  std::vector<std::pair<int, int>> disabled;
  std::vector<SrdfGroup> groups;
  std::string virtual_joint;  // the SRDF's, placing the robot's root in the planning frame
  std::optional<PlanningSceneFile> scene;
  std::optional<MotionPlanRequestFile> request;
  std::vector<WorldObject> objects;
  std::vector<std::string> read;
};

RobotFiles readRobotFiles(const std::string& path, const Keys& keys, const CellFiles& cell) {
  const fs::path dir = fs::path(path).parent_path();
  const auto relative = [&](const std::string& key) { return (dir / keys.text(key)).string(); };
  const std::string urdf = relative("urdf");
  std::vector<std::string> read{path, urdf};
  RobotModel robot = naming(path, "urdf", [&] { return loadUrdf(urdf, &read); });
  RobotFiles f{std::move(robot), {}, {}, {}, {}, {}, {}, {}};
  if (keys.has("srdf")) {
    const std::string srdf = relative("srdf");
    read.push_back(srdf);
    f.disabled = naming(path, "srdf", [&] { return loadDisabledPairs(srdf, f.robot); });
    f.groups = naming(path, "srdf", [&] { return loadSrdfGroups(srdf, f.robot); });
    f.virtual_joint = naming(path, "srdf", [&] {
      return loadSrdfVirtualJoint(srdf, f.robot.links()[f.robot.root()].name);
    });
  }
  if (keys.has("world")) {
    const std::string mesh = relative("world");
    read.push_back(mesh);
    f.objects.push_back({"world", naming(path, "world", [&] { return loadMesh(mesh); }), {}});
  }
  if (!cell.scene.empty() || keys.has("scene")) {
    const std::string scene = cell.scene.empty() ? relative("scene") : cell.scene;
    read.push_back(scene);
    f.scene = naming(path, "scene", [&] { return loadPlanningScene(scene); });
    // The robot's root stands where the scene's virtual joint puts it: the
    // objects, in the planning frame, are taken into the root's.
    const auto placed = f.scene->joint_transforms.find(f.virtual_joint);
    const Eigen::Isometry3d to_root =
        placed == f.scene->joint_transforms.end() ? Eigen::Isometry3d::Identity() : placed->second.inverse();
    for (WorldObject o : f.scene->objects) {
      for (auto& v : o.mesh.vertices) v = to_root * v;
      for (Shape& s : o.shapes) s.pose = to_root * s.pose;
      f.objects.push_back(std::move(o));
    }
  }
  if (!cell.request.empty() || keys.has("request")) {
    const std::string request = cell.request.empty() ? relative("request") : cell.request;
    read.push_back(request);
    f.request = naming(path, "request", [&] { return loadMotionPlanRequest(request); });
  }
  f.read = std::move(read);
  return f;
}

// The values of the joints outside the group: the scene's robot state, then the request's start.
std::vector<std::pair<std::string, double>> heldValues(const RobotFiles& f) {
  std::map<std::string, double> values;
  if (f.scene) values = f.scene->joint_positions;
  if (f.request)
    for (const auto& [name, q] : f.request->start) values[name] = q;
  return {values.begin(), values.end()};
}

}  // namespace

RobotScenario loadRobotScenario(const std::string& name_or_path, EndpointCheck check, TriangleMesh* world_mesh,
                                const CellFiles& cell) {
  const std::string path = resolveScenarioPath(name_or_path);
  const Keys keys(path, problemSection(path));
  keys.allowOnly({"name", "urdf", "srdf", "world", "scene", "request", "group", "start", "goal"});
  RobotFiles f = readRobotFiles(path, keys, cell);
  if (f.request && cell.request.empty() && (keys.has("start") || keys.has("goal")))
    throw InputError(path, keys.has("start") ? "start" : "goal", "given beside request, which sets both ends");
  const std::string asked = keys.text("group", f.request ? f.request->group : std::string());
  const SrdfGroup* group = chooseGroup(f.groups, asked, path, keys.has("group") ? "group" : "request");
  const auto held = [&] {
    try {
      return f.robot.heldExcept(group->joints, heldValues(f));
    } catch (const std::invalid_argument& e) {
      throw InputError(path, "group", e.what());
    }
  };
  RobotModel robot = group ? held() : std::move(f.robot);
  AllowedFromScene allowed = allowedContacts(robot, f.objects, std::move(f.disabled), f.scene ? &*f.scene : nullptr);
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const auto& file : f.read) hash = fnv1a(readFile(file), hash);
  const std::string request_file = cell.request.empty() ? path : cell.request;
  // A robot without a query of its own (a roadmap for the robot rather than a problem): both ends at the middle.
  const bool has_query = f.request || keys.has("start") || keys.has("goal");
  const auto end = [&](const char* key) { return has_query ? jointsOf(keys, key, robot, path) : middleOf(robot); };
  JointState start = f.request ? jointStateOf(robot, f.request->start, request_file, "start_state.joint_state") : end("start");
  JointState goal = f.request ? goalStateOf(robot, f.request->goal, request_file) : end("goal");
  if (world_mesh) {
    *world_mesh = {};
    for (const WorldObject& o : f.objects) world_mesh->append(o.displayMesh());
  }
  JointSpace space(robot.jointLimits());
  RobotScenario s{keys.text("name", fs::path(path).stem().string()),
                  path,
                  hash,
                  std::move(space),
                  std::make_unique<RobotCollisionWorld>(std::move(robot), std::move(f.objects), std::move(allowed.allowed)),
                  std::move(start),
                  std::move(goal),
                  f.read,
                  group ? group->name : std::string(),
                  allowed.used,
                  has_query};
  if (check == EndpointCheck::Require && has_query) requireValidEndpoints(s);
  return s;
}

}  // namespace rsec
