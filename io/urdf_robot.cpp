#include "rsec/io/urdf_robot.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "rsec/io/errors.h"
#include "rsec/io/mesh_loader.h"
#include "rsec/io/read_file.h"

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

// A prism of kSides around the cylinder: its faces touch the cylinder, so
// it holds all of it (a mesh inside would miss contacts).
TriangleMesh cylinderMesh(double radius, double length) {
  constexpr int kSides = 24;
  const double r = radius / std::cos(std::numbers::pi / kSides);
  TriangleMesh m;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSides;
    for (const double z : {-length / 2, length / 2}) m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  const auto v = [](int i, int top) { return static_cast<std::uint32_t>(2 * (i % kSides) + top); };
  const auto bottom_centre = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -length / 2);
  m.vertices.emplace_back(0, 0, length / 2);
  for (int i = 0; i < kSides; ++i) {
    m.triangles.push_back({v(i, 0), v(i + 1, 0), v(i + 1, 1)});
    m.triangles.push_back({v(i, 0), v(i + 1, 1), v(i, 1)});
    m.triangles.push_back({bottom_centre, v(i + 1, 0), v(i, 0)});
    m.triangles.push_back({bottom_centre + 1, v(i, 1), v(i + 1, 1)});
  }
  return m;
}

// Where a URDF's mesh paths start, and what it has read.
struct UrdfFile {
  std::string path;
  fs::path dir;
  std::vector<std::string>* mesh_files;
};

TriangleMesh geometryMesh(const urdf::Geometry& g, const UrdfFile& urdf, const std::string& field) {
  switch (g.type) {
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      const std::string file = resolveMesh(urdf.dir, mesh.filename, urdf.path, field).string();
      TriangleMesh m = loadMesh(file);
      if (urdf.mesh_files) urdf.mesh_files->push_back(file);
      for (auto& p : m.vertices) p = p.cwiseProduct(Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z));
      return m;
    }
    case urdf::Geometry::BOX: {
      const auto& d = static_cast<const urdf::Box&>(g).dim;
      const Eigen::Vector3d half(d.x / 2, d.y / 2, d.z / 2);
      return makeBox(-half, half);
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return cylinderMesh(c.radius, c.length);
    }
    default:
      throw InputError(urdf.path, field, "sphere geometry is not supported; give the link a mesh");
  }
}

TriangleMesh linkMesh(const urdf::Link& link, const UrdfFile& urdf) {
  TriangleMesh merged;
  const std::string field = "link " + link.name + " collision";
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) throw InputError(urdf.path, field, "a collision element without geometry");
    TriangleMesh m = geometryMesh(*c->geometry, urdf, field);
    const Eigen::Isometry3d origin = isometryOf(c->origin);
    for (auto& p : m.vertices) p = origin * p;
    merged.append(m);
  }
  return merged;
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
    default: throw InputError(urdf, field, "floating and planar joints are not supported");
  }
  if (j.mimic) throw InputError(urdf, field, "mimic joints are not supported");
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
    links.push_back({name, linkMesh(*link, file)});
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
    const auto link = [&](const char* attribute) {
      const char* name = e->Attribute(attribute);
      if (!name) throw InputError(srdf_path, field, std::string("no ") + attribute);
      const int i = robot.linkIndex(name);
      if (i < 0) throw InputError(srdf_path, field, std::string("robot ") + robot.name() + " has no link '" + name + "'");
      return i;
    };
    pairs.emplace_back(link("link1"), link("link2"));
  }
  return pairs;
}

}  // namespace rsec
