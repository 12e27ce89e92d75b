#include "rsec/io/moveit_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string_view>

#include "rsec/io/errors.h"
#include "rsec/io/read_file.h"

namespace rsec {
namespace {

// A YAML document read under a budget of nodes, every error naming the file
// and the field.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  YAML::Node load() {
    const std::string text = readFile(path_);
    if (text.size() > kMaxYamlBytes)
      throw InputError(path_, "", "larger than " + std::to_string(kMaxYamlBytes >> 20) + " MB");
    requireShallow(text);
    try {
      YAML::Node root = YAML::Load(text);
      if (!root.IsMap()) throw InputError(path_, "", "not a YAML mapping");
      return root;
    } catch (const YAML::Exception& e) {
      throw InputError(path_, "", std::string("not valid YAML: ") + e.what());
    }
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(path_, field, what);
  }

  // A child, counted against the budget; an undefined node when absent.
  YAML::Node at(const YAML::Node& n, const char* key, const std::string& field) {
    count(field);
    if (!n.IsMap()) fail(field, "not a mapping");
    return n[key];
  }
  YAML::Node required(const YAML::Node& n, const char* key, const std::string& field) {
    YAML::Node child = at(n, key, field);
    if (!child.IsDefined() || child.IsNull()) fail(field + "." + key, "missing");
    return child;
  }
  // A sequence's elements (an absent one: none).
  std::vector<YAML::Node> elements(const YAML::Node& n, const std::string& field) {
    std::vector<YAML::Node> out;
    if (!n.IsDefined() || n.IsNull()) return out;
    if (!n.IsSequence()) fail(field, "not a list");
    for (const auto& e : n) {
      count(field);
      out.push_back(e);
    }
    return out;
  }

  double number(const YAML::Node& n, const std::string& field) {
    count(field);
    if (!n.IsScalar()) fail(field, "not a number");
    double x = 0;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "not a number: '" + n.Scalar() + "'");
    }
    if (!std::isfinite(x)) fail(field, "not a finite number");
    return x;
  }
  std::string text(const YAML::Node& n, const std::string& field) {
    count(field);
    if (!n.IsScalar()) fail(field, "not a name");
    return n.Scalar();
  }
  bool flag(const YAML::Node& n, const std::string& field) {
    count(field);
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field, "not true or false");
    }
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& field) {
    std::vector<double> out;
    const auto all = elements(n, field);
    for (std::size_t i = 0; i < all.size(); ++i) out.push_back(number(all[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }
  // [a, b, ...] or {x: a, y: b, ...} over the given keys.
  std::vector<double> components(const YAML::Node& n, const std::string& field, std::string_view keys) {
    if (n.IsSequence()) {
      std::vector<double> v = numbers(n, field);
      if (v.size() != keys.size()) fail(field, std::to_string(keys.size()) + " numbers expected");
      return v;
    }
    std::vector<double> v;
    for (const char k : keys) v.push_back(number(required(n, std::string(1, k).c_str(), field), field + "." + k));
    return v;
  }

  Eigen::Isometry3d pose(const YAML::Node& n, const std::string& field) {
    const auto p = components(required(n, "position", field), field + ".position", "xyz");
    const auto q = components(required(n, "orientation", field), field + ".orientation", "xyzw");
    return isometry(p, q, field + ".orientation");
  }

  // joint_names: [...] and transforms: [{translation, rotation}] of a
  // sensor_msgs/MultiDOFJointState.
  std::map<std::string, Eigen::Isometry3d> transforms(const YAML::Node& n, const std::string& field) {
    std::map<std::string, Eigen::Isometry3d> out;
    if (!n.IsDefined() || n.IsNull()) return out;
    const auto names = elements(at(n, "joint_names", field), field + ".joint_names");
    const auto transforms = elements(at(n, "transforms", field), field + ".transforms");
    if (names.size() != transforms.size())
      fail(field, std::to_string(names.size()) + " joint names for " + std::to_string(transforms.size()) + " transforms");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string f = field + ".transforms[" + std::to_string(i) + "]";
      const auto t = components(required(transforms[i], "translation", f), f + ".translation", "xyz");
      const auto q = components(required(transforms[i], "rotation", f), f + ".rotation", "xyzw");
      out[text(names[i], field + ".joint_names[" + std::to_string(i) + "]")] =
          isometry(t, q, f + ".rotation");
    }
    return out;
  }

  Eigen::Isometry3d isometry(const std::vector<double>& p, const std::vector<double>& q, const std::string& field) {
    const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
    // MoveIt refuses a quaternion whose norm is off by more than this (1e-3).
    if (std::abs(rotation.norm() - 1) > 1e-3) fail(field, "not a unit quaternion");
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rotation.normalized().toRotationMatrix();
    t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    return t;
  }

  // name: [...] and position: [...] of a sensor_msgs/JointState.
  std::map<std::string, double> jointState(const YAML::Node& n, const std::string& field) {
    std::map<std::string, double> out;
    if (!n.IsDefined() || n.IsNull()) return out;
    const auto names = elements(at(n, "name", field), field + ".name");
    const auto positions = numbers(at(n, "position", field), field + ".position");
    if (names.size() != positions.size())
      fail(field, std::to_string(names.size()) + " names for " + std::to_string(positions.size()) + " positions");
    for (std::size_t i = 0; i < names.size(); ++i)
      out[text(names[i], field + ".name[" + std::to_string(i) + "]")] = positions[i];
    return out;
  }

 private:
  void count(const std::string& field) {
    if (++visited_ > kMaxYamlNodes) fail(field, "more than " + std::to_string(kMaxYamlNodes) + " YAML nodes");
  }
  // yaml-cpp parses nesting by recursion: refuse what would exhaust the
  // stack, nesting by brackets or by indentation ("  - - key:").
  void requireShallow(const std::string& text) const {
    constexpr int kMaxDepth = 256;
    int depth = 0, indent = 0;
    bool line_start = true;
    for (const char c : text) {
      depth += (c == '[' || c == '{') - (c == ']' || c == '}');
      if (c == '\n') line_start = true, indent = 0;
      else if (line_start && (c == ' ' || c == '-')) ++indent;
      else line_start = false;
      if (depth > kMaxDepth || indent > 4 * kMaxDepth) fail("", "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
  }

  std::string path_;
  std::size_t visited_ = 0;
};

Shape primitiveOf(Reader& r, const YAML::Node& n, const std::string& field) {
  const YAML::Node type = r.required(n, "type", field);
  std::string name = type.IsScalar() ? type.Scalar() : "";
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // shape_msgs/SolidPrimitive: BOX 1, SPHERE 2, CYLINDER 3, CONE 4.
  static const std::map<std::string, std::pair<Shape::Kind, std::size_t>> kKinds{
      {"box", {Shape::Kind::kBox, 3}},           {"1", {Shape::Kind::kBox, 3}},
      {"sphere", {Shape::Kind::kSphere, 1}},     {"2", {Shape::Kind::kSphere, 1}},
      {"cylinder", {Shape::Kind::kCylinder, 2}}, {"3", {Shape::Kind::kCylinder, 2}},
      {"cone", {Shape::Kind::kCone, 2}},         {"4", {Shape::Kind::kCone, 2}}};
  const auto kind = kKinds.find(name);
  if (kind == kKinds.end()) r.fail(field + ".type", "unknown primitive '" + name + "' (box, sphere, cylinder, cone)");
  const auto d = r.numbers(r.required(n, "dimensions", field), field + ".dimensions");
  if (d.size() < kind->second.second)
    r.fail(field + ".dimensions", std::to_string(kind->second.second) + " dimensions expected");
  for (const double x : d)
    if (!(x > 0)) r.fail(field + ".dimensions", "a dimension is not positive");
  Shape s{kind->second.first};
  switch (s.kind) {
    case Shape::Kind::kBox: s.size = {d[0], d[1], d[2]}; break;
    case Shape::Kind::kSphere: s.size = {d[0], 0, 0}; break;
    default: s.size = {d[1], d[0], 0}; break;  // [height, radius] -> radius, length
  }
  return s;
}

TriangleMesh meshOf(Reader& r, const YAML::Node& n, const std::string& field) {
  TriangleMesh m;
  const auto vertices = r.elements(r.required(n, "vertices", field), field + ".vertices");
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto v = r.components(vertices[i], field + ".vertices[" + std::to_string(i) + "]", "xyz");
    m.vertices.emplace_back(v[0], v[1], v[2]);
  }
  const auto triangles = r.elements(r.required(n, "triangles", field), field + ".triangles");
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const std::string f = field + ".triangles[" + std::to_string(i) + "]";
    const YAML::Node indices = triangles[i].IsMap() ? r.required(triangles[i], "vertex_indices", f) : triangles[i];
    const auto idx = r.numbers(indices, f);
    if (idx.size() != 3) r.fail(f, "3 vertex indices expected");
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      if (!(idx[k] >= 0 && idx[k] < static_cast<double>(m.vertices.size())) || idx[k] != std::floor(idx[k]))
        r.fail(f, "a vertex index is not one of the mesh's");
      t[k] = static_cast<std::uint32_t>(idx[k]);
    }
    m.triangles.push_back(t);
  }
  if (m.triangles.empty()) r.fail(field, "a mesh without triangles");
  return m;
}

// The poses a list of parts is placed at, one each.
std::vector<Eigen::Isometry3d> posesOf(Reader& r, const YAML::Node& object, const char* key, std::size_t count,
                                       const std::string& field) {
  const auto nodes = r.elements(r.at(object, key, field), field + "." + key);
  if (nodes.size() != count)
    r.fail(field + "." + key, std::to_string(count) + " poses expected, one per part, not " + std::to_string(nodes.size()));
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < nodes.size(); ++i) out.push_back(r.pose(nodes[i], field + "." + key + "[" + std::to_string(i) + "]"));
  return out;
}

WorldObject objectOf(Reader& r, const YAML::Node& n, const std::string& field) {
  WorldObject o;
  o.name = r.text(r.required(n, "id", field), field + ".id");
  const std::string f = "world.collision_objects '" + o.name + "'";
  if (const YAML::Node op = r.at(n, "operation", f); op.IsDefined() && !op.IsNull() && r.number(op, f + ".operation") != 0)
    r.fail(f + ".operation", "only ADD (0) is read");
  // An object pose (newer MoveIt) places its parts; without one they are in the planning frame.
  const YAML::Node pose = r.at(n, "pose", f);
  const Eigen::Isometry3d frame = pose.IsDefined() && !pose.IsNull() ? r.pose(pose, f + ".pose") : Eigen::Isometry3d::Identity();
  const auto primitives = r.elements(r.at(n, "primitives", f), f + ".primitives");
  const auto primitive_poses = posesOf(r, n, "primitive_poses", primitives.size(), f);
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    Shape s = primitiveOf(r, primitives[i], f + ".primitives[" + std::to_string(i) + "]");
    s.pose = frame * primitive_poses[i];
    o.shapes.push_back(s);
  }
  const auto meshes = r.elements(r.at(n, "meshes", f), f + ".meshes");
  const auto mesh_poses = posesOf(r, n, "mesh_poses", meshes.size(), f);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    TriangleMesh m = meshOf(r, meshes[i], f + ".meshes[" + std::to_string(i) + "]");
    for (auto& v : m.vertices) v = frame * mesh_poses[i] * v;
    o.mesh.append(m);
  }
  if (!o.hasGeometry()) r.fail(f, "neither primitives nor meshes");
  return o;
}

void readAllowed(Reader& r, const YAML::Node& acm, PlanningSceneFile& out) {
  const std::string f = "allowed_collision_matrix";
  const auto names = r.elements(r.at(acm, "entry_names", f), f + ".entry_names");
  const auto rows = r.elements(r.at(acm, "entry_values", f), f + ".entry_values");
  if (rows.size() != names.size()) r.fail(f + ".entry_values", "one row per entry name expected");
  std::vector<std::string> name(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) name[i] = r.text(names[i], f + ".entry_names[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string row = f + ".entry_values[" + std::to_string(i) + "]";
    const auto values = r.elements(rows[i].IsMap() ? r.required(rows[i], "enabled", row) : rows[i], row);
    if (values.size() != names.size()) r.fail(row, "one value per entry name expected");
    for (std::size_t j = i + 1; j < values.size(); ++j)
      if (r.flag(values[j], row + "[" + std::to_string(j) + "]")) out.allowed.emplace_back(name[i], name[j]);
  }
  const auto default_names = r.elements(r.at(acm, "default_entry_names", f), f + ".default_entry_names");
  const auto default_values = r.elements(r.at(acm, "default_entry_values", f), f + ".default_entry_values");
  if (default_values.size() != default_names.size()) r.fail(f + ".default_entry_values", "one value per name expected");
  for (std::size_t i = 0; i < default_names.size(); ++i)
    if (r.flag(default_values[i], f + ".default_entry_values[" + std::to_string(i) + "]"))
      out.allowed_always.push_back(r.text(default_names[i], f + ".default_entry_names"));
}

}  // namespace

PlanningSceneFile loadPlanningScene(const std::string& path) {
  Reader r(path);
  const YAML::Node root = r.load();
  PlanningSceneFile out;
  if (const YAML::Node name = r.at(root, "name", "name"); name.IsDefined() && !name.IsNull()) out.name = r.text(name, "name");
  const YAML::Node world = r.at(root, "world", "world");
  if (world.IsDefined() && !world.IsNull())
    for (const auto& o : r.elements(r.at(world, "collision_objects", "world"), "world.collision_objects"))
      out.objects.push_back(objectOf(r, o, "world.collision_objects"));
  if (const YAML::Node state = r.at(root, "robot_state", "robot_state"); state.IsDefined() && !state.IsNull()) {
    out.joint_positions = r.jointState(r.at(state, "joint_state", "robot_state"), "robot_state.joint_state");
    out.joint_transforms = r.transforms(r.at(state, "multi_dof_joint_state", "robot_state"),
                                        "robot_state.multi_dof_joint_state");
  }
  if (const YAML::Node acm = r.at(root, "allowed_collision_matrix", "allowed_collision_matrix");
      acm.IsDefined() && !acm.IsNull())
    readAllowed(r, acm, out);
  return out;
}

MotionPlanRequestFile loadMotionPlanRequest(const std::string& path) {
  Reader r(path);
  const YAML::Node root = r.load();
  MotionPlanRequestFile out;
  if (const YAML::Node g = r.at(root, "group_name", "group_name"); g.IsDefined() && !g.IsNull())
    out.group = r.text(g, "group_name");
  const YAML::Node start = r.required(root, "start_state", "");
  out.start = r.jointState(r.at(start, "joint_state", "start_state"), "start_state.joint_state");
  const auto goals = r.elements(r.required(root, "goal_constraints", ""), "goal_constraints");
  if (goals.empty()) r.fail("goal_constraints", "no goal");
  const auto joints = r.elements(r.at(goals[0], "joint_constraints", "goal_constraints[0]"),
                                 "goal_constraints[0].joint_constraints");
  if (joints.empty()) r.fail("goal_constraints[0].joint_constraints", "no joint goal (only joint goals are read)");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string f = "goal_constraints[0].joint_constraints[" + std::to_string(i) + "]";
    JointGoal g;
    g.joint = r.text(r.required(joints[i], "joint_name", f), f + ".joint_name");
    g.position = r.number(r.required(joints[i], "position", f), f + ".position");
    for (auto [key, value] : {std::pair{"tolerance_above", &g.tolerance_above}, {"tolerance_below", &g.tolerance_below}})
      if (const YAML::Node t = r.at(joints[i], key, f); t.IsDefined() && !t.IsNull()) {
        *value = r.number(t, f + "." + key);
        if (*value < 0) r.fail(f + "." + key, "negative");
      }
    out.goal.push_back(g);
  }
  if (const YAML::Node t = r.at(root, "allowed_planning_time", ""); t.IsDefined() && !t.IsNull()) {
    out.allowed_planning_time = r.number(t, "allowed_planning_time");
    if (!(*out.allowed_planning_time > 0)) r.fail("allowed_planning_time", "not positive");
  }
  return out;
}

}  // namespace rsec
