#include "rsec/io/urdf_robot.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "rsec/io/errors.h"
#include "rsec/io/mesh_loader.h"
#include "rsec/io/read_file.h"
#include "rsec/io/warnings.h"

namespace rsec {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d isometryOf(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

std::vector<std::string>& packagePathSetting() {
  static std::vector<std::string> roots;
  return roots;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::string item;
  for (std::istringstream in(list); std::getline(in, item, ':');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// Where package NAME is under `root`: the root itself when it is named so, or ROOT/NAME.
std::optional<fs::path> packageUnder(const fs::path& root, const std::string& package) {
  if (root.filename() == package && fs::is_directory(root)) return root;
  if (fs::is_directory(root / package)) return root / package;
  return std::nullopt;
}

// package://NAME/rest in the first root of the search path that holds NAME:
// setPackagePath's, else ROS_PACKAGE_PATH's, else the URDF's folder and
// each folder above it, as packages sit in a workspace.
fs::path resolveMesh(const fs::path& urdf_dir, const std::string& uri, const std::string& urdf,
                     const std::string& field) {
  constexpr std::string_view kPackage = "package://", kFile = "file://";
  if (uri.starts_with(kFile)) return uri.substr(kFile.size());
  if (!uri.starts_with(kPackage)) return urdf_dir / uri;
  const std::string rest = uri.substr(kPackage.size());
  const auto slash = rest.find('/');
  if (slash == std::string::npos) throw InputError(urdf, field, "'" + uri + "' names no file in its package");
  const std::string package = rest.substr(0, slash);
  std::vector<std::string> roots = packagePathSetting();
  const char* ros = std::getenv("ROS_PACKAGE_PATH");
  if (roots.empty() && ros) roots = split(ros);
  std::string searched = roots.empty() ? "beside or above the URDF" : "in the package path";
  if (roots.empty())
    for (fs::path dir = fs::absolute(urdf_dir); !dir.empty(); dir = dir.parent_path()) {
      roots.push_back(dir.string());
      if (dir == dir.root_path()) break;
    }
  for (const auto& root : roots)
    if (const auto dir = packageUnder(root, package)) return *dir / rest.substr(slash + 1);
  throw InputError(urdf, field, "package '" + package + "' of '" + uri + "' is not " + searched);
}

// Where a URDF's mesh paths start, and what it has read.
struct UrdfFile {
  std::string path;
  fs::path dir;
  std::vector<std::string>* mesh_files;
};

Shape shapeOf(Shape::Kind kind, Eigen::Vector3d size, const std::string& urdf, const std::string& field) {
  if (!size.allFinite() || !(size.minCoeff() > 0))
    throw InputError(urdf, field, "a box, sphere or cylinder needs positive finite dimensions");
  return Shape{kind, size};
}

// A collision element's geometry in the link frame: a mesh is merged into
// the link's mesh, a primitive kept as FCL's shape.
void addGeometry(const urdf::Collision& c, const UrdfFile& urdf, const std::string& field, RobotLink& link) {
  const Eigen::Isometry3d origin = isometryOf(c.origin);
  const urdf::Geometry& g = *c.geometry;
  Shape shape;
  switch (g.type) {
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      const std::string file = resolveMesh(urdf.dir, mesh.filename, urdf.path, field).string();
      TriangleMesh m = loadMesh(file);
      if (urdf.mesh_files) urdf.mesh_files->push_back(file);
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      for (auto& p : m.vertices) p = origin * p.cwiseProduct(scale);
      link.collision.append(m);
      return;
    }
    case urdf::Geometry::BOX: {
      const auto& d = static_cast<const urdf::Box&>(g).dim;
      shape = shapeOf(Shape::Kind::kBox, {d.x, d.y, d.z}, urdf.path, field);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(g);
      shape = shapeOf(Shape::Kind::kCylinder, {cyl.radius, cyl.length, 1}, urdf.path, field);
      break;
    }
    case urdf::Geometry::SPHERE:
      shape = shapeOf(Shape::Kind::kSphere, {static_cast<const urdf::Sphere&>(g).radius, 1, 1}, urdf.path, field);
      break;
    default: throw InputError(urdf.path, field, "unknown geometry type");
  }
  shape.pose = origin;
  link.shapes.push_back(shape);
}

RobotLink linkOf(const urdf::Link& link, const UrdfFile& urdf) {
  RobotLink out{link.name, {}, {}};
  const std::string field = "link " + link.name + " collision";
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) throw InputError(urdf.path, field, "a collision element without geometry");
    addGeometry(*c, urdf, field, out);
  }
  return out;
}

RobotJoint jointOf(const urdf::Joint& j, const std::vector<std::string>& names,
                   const std::string& urdf) {
  const std::string field = "joint " + j.name;
  RobotJoint out;
  out.name = j.name;
  switch (j.type) {
    case urdf::Joint::REVOLUTE: out.type = JointType::kRevolute; break;
    case urdf::Joint::CONTINUOUS: out.type = JointType::kContinuous; break;
    case urdf::Joint::PRISMATIC: out.type = JointType::kPrismatic; break;
    case urdf::Joint::FIXED: out.type = JointType::kFixed; break;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
      // A mobile base: rsec plans in the arm's joints, so the base stays
      // where its zero pose puts it.
      warn(urdf + ": " + field + ": a floating or planar joint is held at its zero pose");
      out.type = JointType::kFixed;
      break;
    default: throw InputError(urdf, field, "unknown joint type");
  }
  if (j.mimic) {
    out.mimic = j.mimic->joint_name;
    out.multiplier = j.mimic->multiplier;
    out.offset = j.mimic->offset;
  }
  const auto index = [&](const std::string& link) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == link) return static_cast<int>(i);
    throw InputError(urdf, field, "link '" + link + "' does not exist");
  };
  out.parent = index(j.parent_link_name);
  out.child = index(j.child_link_name);
  out.origin = isometryOf(j.parent_to_joint_origin_transform);
  out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
  if (out.type == JointType::kRevolute || out.type == JointType::kPrismatic) {
    if (!j.limits) throw InputError(urdf, field, "a revolute or prismatic joint needs <limit lower upper>");
    out.lower = j.limits->lower;
    out.upper = j.limits->upper;
  }
  return out;
}

}  // namespace

void setPackagePath(const std::string& roots) { packagePathSetting() = split(roots); }

RobotModel loadUrdf(const std::string& path, std::vector<std::string>* mesh_files) {
  const std::string xml = readFile(path);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw InputError(path, "", "not a valid URDF (urdfdom could not parse it)");
  const UrdfFile file{path, fs::path(path).parent_path(), mesh_files};
  std::vector<RobotLink> links;
  std::vector<std::string> names;
  for (const auto& [name, link] : model->links_) {
    links.push_back(linkOf(*link, file));
    names.push_back(name);
  }
  std::vector<RobotJoint> joints;
  for (const auto& [name, joint] : model->joints_) joints.push_back(jointOf(*joint, names, path));
  try {
    return RobotModel(model->getName(), std::move(links), std::move(joints));
  } catch (const std::invalid_argument& e) {
    throw InputError(path, "", e.what());
  }
}

namespace {

TiXmlDocument parseXml(const std::string& path) {
  const std::string xml = readFile(path);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error() || !doc.RootElement()) throw InputError(path, "", std::string("not valid XML: ") + doc.ErrorDesc());
  return doc;
}

// An SRDF group's joints (as joint indices), its subgroups resolved.
class GroupReader {
 public:
  GroupReader(const std::string& path, const TiXmlElement& root, const RobotModel& robot)
      : path_(path), root_(root), robot_(robot) {}

  std::vector<int> joints(const std::string& group, int depth = 0) {
    const std::string field = "group " + group;
    if (depth > 64) throw InputError(path_, field, "its subgroups form a cycle");
    const TiXmlElement* g = find(group);
    if (!g) throw InputError(path_, field, "no such group");
    std::vector<int> out;
    for (const TiXmlElement* m = g->FirstChildElement(); m; m = m->NextSiblingElement()) {
      const std::string kind = m->Value();
      if (kind == "joint") out.push_back(joint(attribute(*m, "name", field), field));
      else if (kind == "link") out.push_back(jointPlacing(link(attribute(*m, "name", field), field)));
      else if (kind == "chain") chain(*m, field, out);
      else if (kind == "group") {
        const auto sub = joints(attribute(*m, "name", field), depth + 1);
        out.insert(out.end(), sub.begin(), sub.end());
      }
    }
    return out;
  }

 private:
  const TiXmlElement* find(const std::string& group) const {
    for (const TiXmlElement* g = root_.FirstChildElement("group"); g; g = g->NextSiblingElement("group"))
      if (const char* n = g->Attribute("name"); n && group == n) return g;
    return nullptr;
  }
  std::string attribute(const TiXmlElement& e, const char* name, const std::string& field) const {
    const char* v = e.Attribute(name);
    if (!v) throw InputError(path_, field + " " + e.Value() + " line " + std::to_string(e.Row()), std::string("no ") + name);
    return v;
  }
  int joint(const std::string& name, const std::string& field) const {
    for (int i = 0; i < static_cast<int>(robot_.joints().size()); ++i)
      if (robot_.joints()[i].name == name) return i;
    throw InputError(path_, field, "robot " + robot_.name() + " has no joint '" + name + "'");
  }
  int link(const std::string& name, const std::string& field) const {
    const int l = robot_.linkIndex(name);
    if (l < 0) throw InputError(path_, field, "robot " + robot_.name() + " has no link '" + name + "'");
    return l;
  }
  int jointPlacing(int link) const {  // -1 for the root
    for (int i = 0; i < static_cast<int>(robot_.joints().size()); ++i)
      if (robot_.joints()[i].child == link) return i;
    return -1;
  }
  // The joints from the tip up to the base.
  void chain(const TiXmlElement& m, const std::string& field, std::vector<int>& out) const {
    const int base = link(attribute(m, "base_link", field), field), tip = link(attribute(m, "tip_link", field), field);
    std::vector<int> path;
    for (int l = tip; l != base;) {
      const int j = jointPlacing(l);
      if (j < 0) throw InputError(path_, field + " chain", "base_link is not above tip_link");
      path.push_back(j);
      l = robot_.joints()[j].parent;
    }
    out.insert(out.end(), path.rbegin(), path.rend());
  }

  const std::string& path_;
  const TiXmlElement& root_;
  const RobotModel& robot_;
};

}  // namespace

std::vector<SrdfGroup> loadSrdfGroups(const std::string& srdf_path, const RobotModel& robot) {
  const TiXmlDocument doc = parseXml(srdf_path);
  GroupReader reader(srdf_path, *doc.RootElement(), robot);
  std::vector<SrdfGroup> groups;
  for (const TiXmlElement* g = doc.RootElement()->FirstChildElement("group"); g; g = g->NextSiblingElement("group")) {
    const char* name = g->Attribute("name");
    if (!name) throw InputError(srdf_path, "group line " + std::to_string(g->Row()), "no name");
    const std::vector<int> members = reader.joints(name);
    SrdfGroup group{name, {}, g->FirstChildElement("chain") != nullptr};
    for (const int a : robot.activeJoints())
      if (std::find(members.begin(), members.end(), a) != members.end()) group.joints.push_back(robot.joints()[a].name);
    groups.push_back(std::move(group));
  }
  return groups;
}

std::string loadSrdfVirtualJoint(const std::string& srdf_path, const std::string& root_link) {
  const TiXmlDocument doc = parseXml(srdf_path);
  for (const TiXmlElement* v = doc.RootElement()->FirstChildElement("virtual_joint"); v;
       v = v->NextSiblingElement("virtual_joint"))
    if (const char* child = v->Attribute("child_link"); child && root_link == child)
      if (const char* name = v->Attribute("name")) return name;
  return {};
}

std::vector<std::pair<int, int>> loadDisabledPairs(const std::string& srdf_path, const RobotModel& robot) {
  const TiXmlDocument doc = parseXml(srdf_path);
  std::vector<std::pair<int, int>> pairs;
  for (const TiXmlElement* e = doc.RootElement()->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const std::string field = "disable_collisions line " + std::to_string(e->Row());
    // A pair naming a link the robot lacks is skipped with a warning: SRDFs are shared between robot variants.
    const auto link = [&](const char* attribute) {
      const char* name = e->Attribute(attribute);
      if (!name) throw InputError(srdf_path, field, std::string("no ") + attribute);
      const int i = robot.linkIndex(name);
      if (i < 0) warn(srdf_path + ": " + field + ": robot " + robot.name() + " has no link '" + name + "'; pair skipped");
      return i;
    };
    const int a = link("link1"), b = link("link2");
    if (a >= 0 && b >= 0) pairs.emplace_back(a, b);
  }
  return pairs;
}

}  // namespace rsec
