#include "rsec/core/robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rsec {
namespace {

bool moves(const RobotJoint& j) { return j.type != JointType::kFixed; }

Eigen::Isometry3d motion(const RobotJoint& j, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (j.type == JointType::kPrismatic) m.translation() = q * j.axis;
  else if (moves(j)) m.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  return m;
}

void check(const RobotJoint& j, int links) {
  const auto fail = [&](const std::string& why) { throw std::invalid_argument("joint " + j.name + ": " + why); };
  if (j.parent < 0 || j.parent >= links || j.child < 0 || j.child >= links) fail("link index out of range");
  if (j.parent == j.child) fail("joins a link to itself");
  if (moves(j) && !(j.axis.norm() > 0)) fail("axis has zero length");
  if ((j.type == JointType::kRevolute || j.type == JointType::kPrismatic) && !(j.upper > j.lower))
    fail("upper limit must exceed lower");
}

}  // namespace

TriangleMesh RobotLink::displayMesh() const {
  TriangleMesh m = collision;
  for (const Shape& s : shapes) m.append(s.tessellated());
  return m;
}

RobotModel::RobotModel(std::string name, std::vector<RobotLink> links, std::vector<RobotJoint> joints)
    : name_(std::move(name)), links_(std::move(links)), joints_(std::move(joints)) {
  for (RobotJoint& j : joints_) {
    check(j, static_cast<int>(links_.size()));
    if (moves(j)) j.axis.normalize();
  }
  orderJoints();
  resolveMimics();
  link_moves_.assign(links_.size(), false);
  for (const RobotJoint& j : joints_) link_moves_[j.child] = moves(j) || link_moves_[j.parent];
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i)
    if (moves(joints_[i]) && follow_[i].leader < 0) active_.push_back(i);
  for (const int i : active_) {
    double reach = jointReach(i);
    for (int m = 0; m < static_cast<int>(joints_.size()); ++m)
      if (follow_[m].leader == i) reach += std::fabs(follow_[m].multiplier) * jointReach(m);
    reach_.push_back(reach);
  }
}

// Each mimic joint to the active joint it follows in the end: a chain of
// mimics composes (q = m2 (m1 q0 + o1) + o2).
void RobotModel::resolveMimics() {
  const auto index = [&](const std::string& n) {
    for (int i = 0; i < static_cast<int>(joints_.size()); ++i)
      if (joints_[i].name == n) return i;
    return -1;
  };
  follow_.assign(joints_.size(), Follow{});
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i) {
    const RobotJoint& j = joints_[i];
    if (j.mimic.empty()) continue;
    Follow f{index(j.mimic), j.multiplier, j.offset};
    for (std::size_t hops = 0; f.leader >= 0 && !joints_[f.leader].mimic.empty(); ++hops) {
      if (hops == joints_.size()) throw std::invalid_argument("joint " + j.name + ": its mimic joints form a cycle");
      const RobotJoint& via = joints_[f.leader];
      f = {index(via.mimic), f.multiplier * via.multiplier, f.multiplier * via.offset + f.offset};
    }
    if (f.leader < 0 || !moves(joints_[f.leader]) || !moves(j))
      throw std::invalid_argument("joint " + j.name + ": mimics '" + j.mimic + "', which is not a moving joint");
    follow_[i] = f;
  }
}

// How far a prismatic joint can slide from its origin: over its limits, or a
// mimic joint's over its leader's.
double RobotModel::slideReach(std::size_t joint) const {
  const Follow& f = follow_[joint];
  const RobotJoint& range = f.leader >= 0 ? joints_[f.leader] : joints_[joint];
  const auto at = [&](double q) { return std::fabs(f.leader >= 0 ? f.multiplier * q + f.offset : q); };
  return std::max(at(range.lower), at(range.upper));
}

double RobotModel::jointReach(int joint) const {
  return joints_[joint].type == JointType::kPrismatic ? 1.0 : subtreeReach(joints_[joint].child);
}

// Depth first from the root, a link's joints in the order given: a chain's
// joints come in chain order, and a joint always after its parent's.
void RobotModel::orderJoints() {
  std::vector<int> parent_joint(links_.size(), -1);
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i) {
    int& p = parent_joint[joints_[i].child];
    if (p >= 0) throw std::invalid_argument("link " + links_[joints_[i].child].name + " is the child of two joints");
    p = i;
  }
  for (int l = 0; l < static_cast<int>(links_.size()); ++l) {
    if (parent_joint[l] >= 0) continue;
    if (root_ >= 0) throw std::invalid_argument("links " + links_[root_].name + " and " + links_[l].name +
                                                " are both roots: the joints do not join every link");
    root_ = l;
  }
  if (root_ < 0) throw std::invalid_argument("the joints form a cycle: no link is the root");
  std::vector<RobotJoint> ordered;
  std::vector<int> stack{root_};
  while (!stack.empty()) {
    const int link = stack.back();
    stack.pop_back();
    for (auto j = joints_.rbegin(); j != joints_.rend(); ++j)
      if (j->parent == link) stack.push_back(j->child);
    if (link != root_) ordered.push_back(joints_[parent_joint[link]]);
  }
  if (ordered.size() != joints_.size()) throw std::invalid_argument("the joints form a cycle");
  joints_ = std::move(ordered);
}

double RobotModel::subtreeReach(int link) const {
  double reach = 0;
  for (const auto& v : links_[link].collision.vertices) reach = std::max(reach, v.norm());
  for (const Shape& s : links_[link].shapes) reach = std::max(reach, s.reach());
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const RobotJoint& j = joints_[i];
    if (j.parent != link) continue;
    const double slide = j.type == JointType::kPrismatic ? slideReach(i) : 0.0;
    reach = std::max(reach, j.origin.translation().norm() + slide + subtreeReach(j.child));
  }
  return reach;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(links_.size()); ++i)
    if (links_[i].name == name) return i;
  return -1;
}

std::vector<JointLimits> RobotModel::jointLimits() const {
  std::vector<JointLimits> limits;
  for (const int i : active_) {
    const RobotJoint& j = joints_[i];
    limits.push_back({j.lower, j.upper, j.type == JointType::kContinuous, 1.0, j.name});
  }
  return limits;
}

std::vector<Eigen::Isometry3d> RobotModel::linkPoses(const JointState& q) const {
  if (q.size() != static_cast<Eigen::Index>(active_.size()))
    throw std::invalid_argument("a state of " + std::to_string(q.size()) + " joint values for a robot of " +
                                std::to_string(active_.size()) + " joints");
  std::vector<double> value(joints_.size(), 0.0);
  for (std::size_t k = 0; k < active_.size(); ++k) value[active_[k]] = q[static_cast<Eigen::Index>(k)];
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const RobotJoint& j = joints_[i];
    const Follow& f = follow_[i];
    const double v = f.leader >= 0 ? f.multiplier * value[f.leader] + f.offset : value[i];
    poses[j.child] = poses[j.parent] * j.origin * motion(j, v);
  }
  return poses;
}

double RobotModel::displacementBound(const JointSpace& space, const JointState& a, const JointState& b) const {
  double bound = 0;
  for (int k = 0; k < static_cast<int>(reach_.size()); ++k) bound += reach_[k] * std::fabs(space.difference(k, a[k], b[k]));
  constexpr double kRounding = 1e-9;  // relative: a bound must never fall short by a rounding error
  return bound * (1.0 + kRounding);
}

std::vector<std::pair<int, int>> RobotModel::adjacentLinks() const {
  std::vector<int> parent(links_.size(), -1);
  for (const RobotJoint& j : joints_) parent[j.child] = j.parent;
  std::vector<std::pair<int, int>> pairs;
  for (const RobotJoint& j : joints_) {
    int p = j.parent;
    pairs.emplace_back(std::min(p, j.child), std::max(p, j.child));
    while (!links_[p].hasGeometry() && parent[p] >= 0) {
      p = parent[p];
      pairs.emplace_back(std::min(p, j.child), std::max(p, j.child));
    }
  }
  return pairs;
}

double RobotModel::defaultPosition(const RobotJoint& j) {
  if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) return std::clamp(0.0, j.lower, j.upper);
  return 0.0;
}

RobotModel RobotModel::heldExcept(const std::vector<std::string>& group,
                                  const std::vector<std::pair<std::string, double>>& values) const {
  const auto in = [](const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const std::string& n : group) {
    const auto it = std::find_if(active_.begin(), active_.end(), [&](int i) { return joints_[i].name == n; });
    if (it == active_.end()) throw std::invalid_argument("group joint '" + n + "' is no moving joint of " + name_);
  }
  std::vector<double> q(joints_.size(), 0.0);
  std::vector<bool> held(joints_.size(), false);
  for (const int i : active_) {
    if (in(group, joints_[i].name)) continue;
    held[i] = true;
    q[i] = defaultPosition(joints_[i]);
    for (const auto& [name, value] : values)
      if (name == joints_[i].name) q[i] = value;
  }
  std::vector<RobotJoint> joints = joints_;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Follow& f = follow_[i];
    const bool follows_held = f.leader >= 0 && held[f.leader];
    if (!held[i] && !follows_held) continue;
    const double value = follows_held ? f.multiplier * q[f.leader] + f.offset : q[i];
    joints[i].origin = joints[i].origin * motion(joints[i], value);
    joints[i].type = JointType::kFixed;
    joints[i].mimic.clear();
  }
  return RobotModel(name_, links_, std::move(joints));
}

}  // namespace rsec
