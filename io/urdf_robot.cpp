#include "rsec/io/urdf_robot.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>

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

// package://NAME/rest: NAME beside the URDF or in a directory above it, as
// packages sit in a workspace.
fs::path resolveMesh(const fs::path& urdf_dir, const std::string& uri, const std::string& urdf,
                     const std::string& field) {
  constexpr std::string_view kPackage = "package://", kFile = "file://";
  if (uri.starts_with(kFile)) return uri.substr(kFile.size());
  if (!uri.starts_with(kPackage)) return urdf_dir / uri;
  const std::string rest = uri.substr(kPackage.size());
  const auto slash = rest.find('/');
  if (slash == std::string::npos) throw InputError(urdf, field, "'" + uri + "' names no file in its package");
  const std::string package = rest.substr(0, slash);
  for (fs::path dir = fs::absolute(urdf_dir); !dir.empty(); dir = dir.parent_path()) {
    if (dir.filename() == package) return dir / rest.substr(slash + 1);
    if (fs::is_directory(dir / package)) return dir / package / rest.substr(slash + 1);
    if (dir == dir.root_path()) break;
  }
  throw InputError(urdf, field, "package '" + package + "' of '" + uri + "' is not beside or above the URDF");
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

std::vector<std::pair<int, int>> loadDisabledPairs(const std::string& srdf_path, const RobotModel& robot) {
  const std::string xml = readFile(srdf_path);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error() || !doc.RootElement())
    throw InputError(srdf_path, "", std::string("not valid XML: ") + doc.ErrorDesc());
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
